#include "gaitswarm/problem/train_config.hpp"

#include <algorithm>
#include <limits>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"

namespace gaitswarm::problem {

std::int64_t TrainConfig::max_iterations() const {
  const std::int64_t particles = std::int64_t{groups()} * agents_per_group();
  return std::max<std::int64_t>(1, run.max_evaluations / particles);
}

TrainConfig parse_train_config(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw ConfigError(source + ": top level must be a JSON object");
  TrainConfig c;
  c.raw = j;
  nlohmann::json rest = j;
  if (rest.contains("distributed")) {
    ConfigReader d(rest.at("distributed"), source, "distributed");
    d.read("eval_cost_ms", c.distributed.eval_cost_ms, 0.0, 60000.0);
    if (d.has("target_cost")) {
      double t = 0.0;
      d.read("target_cost", t, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
      c.distributed.target_cost = t;
    }
    d.read("wall_time_s", c.distributed.wall_time_s, 0.0, 1e7);
    d.read("retry_s", c.distributed.retry_s, 1.0, 86400.0);
    d.read("straggler_deadline_s", c.distributed.straggler_deadline_s, 0.0, 86400.0);
    d.finish();
    rest.erase("distributed");
  }
  if (rest.contains("simulator")) {
    ConfigReader d(rest.at("simulator"), source, "simulator");
    d.read("physics", c.simulator.physics, {"fast", "exact"});
    d.read("rcssserver3d", c.simulator.rcssserver3d);
    d.finish();
    rest.erase("simulator");
  }
  ConfigReader r(rest, source);
  c.run = optim::read_run_config(r);
  if (c.run.algorithm != optim::Algorithm::pclpso && c.run.algorithm != optim::Algorithm::clpso) {
    throw ConfigError(source + ": key \"algorithm\": the distributed daemons run clpso or pclpso, not \"" +
                      optim::to_string(c.run.algorithm) + "\" (use `gaitswarm compare` for the baselines)");
  }
  return c;
}

TrainConfig load_train_config(const std::filesystem::path& file) {
  ConfigReader r = ConfigReader::from_file(file);
  return parse_train_config(r.json(), file.string());
}

}  // namespace gaitswarm::problem
