#include "gaitswarm/fitness/gait_files.hpp"

#include <fstream>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"

namespace gaitswarm::fitness {

namespace fs = std::filesystem;

fs::path resolve_config_path(const std::string& path) {
  const fs::path p(path);
  if (fs::exists(p)) return p;
  if (p.is_absolute()) throw ConfigError(path + ": cannot open file");
  fs::path rel = p;
  if (auto it = p.begin(); it != p.end() && *it == "configs") {
    rel.clear();
    for (++it; it != p.end(); ++it) rel /= *it;
  }
  fs::path dir;
  try {
    dir = walk_engine::find_config_dir();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": cannot open file: not found in the working directory, and " + e.what());
  }
  if (fs::exists(dir / rel)) return dir / rel;
  throw ConfigError(path + ": cannot open file: not found in the working directory nor in " + dir.string());
}

namespace {

constexpr const char* kDefaultWalk = "configs/walk/default.json";

walk_engine::WalkParameters load_with_base(const std::string& path, const std::vector<walk_engine::ParameterSpec>& table,
                                           int depth) {
  const fs::path file = resolve_config_path(path);
  const nlohmann::json j = ConfigReader::from_file(file).json();
  walk_engine::WalkParameters under{};
  const bool walk_config = j.is_object() && (j.contains("optimised") || j.contains("fixed"));
  if (!walk_config) {
    // An overlay: a training result on its describe.base, anything else on the default walk.
    if (depth > 8) throw ConfigError(file.string() + ": describe.base chain is too long (a loop?)");
    std::string below = kDefaultWalk;
    if (j.is_object() && j.contains("parameters"))
      if (auto d = j.find("describe"); d != j.end() && d->is_object() && d->contains("base") && d->at("base").is_string())
        below = d->at("base").get<std::string>();
    under = load_with_base(below, table, depth + 1);
  }
  return walk_engine::load_walk_parameter_file(file, under, table);
}

}  // namespace

walk_engine::WalkParameters load_gait_file(const std::string& path, const std::vector<walk_engine::ParameterSpec>& table) {
  return load_with_base(path, table, 0);
}


std::optional<std::pair<double, double>> read_gait_switch(const std::string& file) {
  if (file.empty()) return std::nullopt;
  fs::path found;
  try {
    found = resolve_config_path(file);
  } catch (const ConfigError&) {
    return std::nullopt;
  }
  std::ifstream in(found);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("describe") || !j.at("describe").is_object()) return std::nullopt;
  const auto& d = j.at("describe");
  if (!d.contains("switch") || !d.at("switch").is_object()) return std::nullopt;
  const auto& s = d.at("switch");
  const double rate = s.value("turn_rate", -1.0), blend = s.value("blend_s", -1.0);
  if (!(rate >= 0.0 && rate <= 10.0 && blend >= 0.0 && blend <= 5.0))
    throw ConfigError(file + ": describe.switch needs turn_rate in [0, 10] and blend_s in [0, 5]");
  return std::pair{rate, blend};
}


}  // namespace gaitswarm::fitness
