#include "gaitswarm/optim/run_config.hpp"

#include <stdexcept>
#include <vector>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/pso/benchmark_functions.hpp"

namespace gaitswarm::optim {

namespace {
const std::vector<std::string> kAlgorithms = {"clpso", "pclpso", "pso", "cmaes", "ga", "cfo"};
}

std::string to_string(Algorithm a) { return kAlgorithms.at(static_cast<std::size_t>(a)); }

Algorithm parse_algorithm(const std::string& name) {
  for (std::size_t i = 0; i < kAlgorithms.size(); ++i) {
    if (kAlgorithms[i] == name) return static_cast<Algorithm>(i);
  }
  throw std::invalid_argument("unknown algorithm \"" + name + "\"");
}

RunConfig read_run_config(ConfigReader& r) {
  RunConfig c;
  std::string algorithm = to_string(c.algorithm);
  r.require("algorithm", algorithm, kAlgorithms);
  c.algorithm = parse_algorithm(algorithm);

  ConfigReader o = r.child("objective");
  std::vector<std::string> functions;
  for (pso::FunctionKind k : pso::all_function_kinds()) functions.push_back(pso::to_string(k));
  functions.emplace_back("gait");
  o.require("function", c.objective.function, functions);
  o.read("dimension", c.objective.dimension, 1, 1000);
  o.read("rotated", c.objective.rotated);
  o.read("rotation_seed", c.objective.rotation_seed);
  o.read("parameter_space", c.objective.parameter_space);
  o.read("base", c.objective.base);
  o.read("fitness", c.objective.fitness);
  o.read("init_spread", c.objective.init_spread, 0.0, 1.0);
  o.read("switch_from_base", c.objective.switch_from_base);
  o.read("switch_turn_rate", c.objective.switch_turn_rate, 0.0, 10.0);
  o.read("switch_blend_s", c.objective.switch_blend_s, 0.0, 5.0);
  if (c.objective.function == "rosenbrock" && c.objective.dimension < 2) {
    o.fail("dimension", "must be >= 2 for rosenbrock");
  }
  if (c.objective.is_gait() && c.objective.parameter_space.empty()) {
    o.fail("parameter_space", "is required for the gait objective");
  }
  o.finish();

  r.read("max_evaluations", c.max_evaluations, std::int64_t{1}, std::int64_t{1000000000000});
  r.read("seed", c.seed);

  ConfigReader s = r.child("swarm");
  s.read("groups", c.topology.groups, 1, 1000);
  s.read("agents_per_group", c.topology.agents_per_group, 1, 100000);
  s.read("exchange_period", c.topology.exchange_period, 1, 1000000);
  std::string update = c.pool_update == pso::PoolUpdate::immediate ? "immediate" : "per_iteration";
  s.read("pool_update", update, {"immediate", "per_iteration"});
  c.pool_update = update == "immediate" ? pso::PoolUpdate::immediate : pso::PoolUpdate::per_iteration;
  s.finish();
  if (c.algorithm == Algorithm::clpso) c.topology.groups = 1;

  auto section = [&r](std::string_view key, auto& params) {
    ConfigReader sub = r.child(key);
    params.read(sub);
    sub.finish();
  };
  section("clpso", c.clpso);
  section("pso", c.pso);
  section("cmaes", c.cmaes);
  section("ga", c.ga);
  section("cfo", c.cfo);
  r.finish();
  return c;
}

RunConfig load_run_config(const std::filesystem::path& file) {
  ConfigReader r = ConfigReader::from_file(file);
  return read_run_config(r);
}

}  // namespace gaitswarm::optim
