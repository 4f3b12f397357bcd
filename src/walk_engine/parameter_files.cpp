#include "gaitswarm/walk_engine/parameter_files.hpp"

#include <algorithm>
#include <cstdlib>

#include "gaitswarm/common/error.hpp"
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

namespace gaitswarm::walk_engine {

std::filesystem::path find_config_dir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> tried;
  auto ok = [&](const fs::path& d) {
    tried.push_back(d);
    std::error_code ec;
    return fs::exists(d / "walk" / "default.json", ec);
  };
  if (const char* env = std::getenv("GAITSWARM_CONFIG_DIR"); env && *env && ok(env)) return env;
  if (ok(fs::current_path() / "configs")) return fs::current_path() / "configs";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path d = exe.parent_path();
    for (int i = 0; i <= 5 && !d.empty(); ++i, d = d.parent_path()) {
      if (ok(d / "configs")) return d / "configs";
      if (d == d.root_path()) break;
    }
    if (ok(exe.parent_path().parent_path() / "share" / "gaitswarm" / "configs"))
      return exe.parent_path().parent_path() / "share" / "gaitswarm" / "configs";
  }
  std::string msg = "configs directory with walk/default.json not found; tried:";
  for (const auto& t : tried) {
    msg.push_back(' ');
    msg.append(t.string());
  }
  msg.append(" (set GAITSWARM_CONFIG_DIR)");
  throw ConfigError(msg);
}

WalkParameters load_walk_parameter_file(const std::filesystem::path& file, const WalkParameters& base,
                                        const std::vector<ParameterSpec>& table) {
  ConfigReader r = ConfigReader::from_file(file);
  if (r.has("optimised") || r.has("fixed")) return read_walk_parameters(r, table);
  WalkParameters p = base;
  std::vector<double> x = to_vector(base, table);
  const auto names = table_names(table);
  auto overlay = [&](ConfigReader& obj) {
    for (std::size_t i = 0; i < names.size(); ++i) obj.read(names[i], x[i], table[i].lower, table[i].upper);
    // A result trained with extension rows read through a table without them: the extension
    // values still apply, within their documented ranges.
    for (const auto& [key, value] : obj.json().items()) {
      double lo = 0, hi = 0, v = 0;
      if (std::find(names.begin(), names.end(), key) != names.end() || !is_extension_parameter(key, &lo, &hi)) continue;
      obj.read(key, v, lo, hi);
      set_parameter(p, key, v);
    }
    obj.finish();
  };
  if (r.has("parameters")) {
    ConfigReader obj = r.child("parameters");
    overlay(obj);
    // A training result carries run metadata (run_id, cost, seeds, ...) besides the
    // parameters; only the parameters object is checked strictly.
  } else {
    overlay(r);
  }
  return from_vector(p, x, table);
}

}  // namespace gaitswarm::walk_engine
