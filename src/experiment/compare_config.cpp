#include "gaitswarm/experiment/compare_config.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"

namespace gaitswarm::experiment {

namespace {

using nlohmann::json;

/// A verbatim sub-object (absent: {}); anything but an object is an error naming the key.
json object_block(ConfigReader& r, const char* key) {
  if (!r.has(key)) return json::object();
  const json& v = r.raw(key);
  if (!v.is_object()) r.fail(key, "must be an object");
  return v;
}

}  // namespace

bool CompareConfig::is_gait() const { return objective.value("function", std::string()) == "gait"; }

json CompareConfig::run_config_json(optim::Algorithm a, std::uint64_t seed) const {
  json j = {{"algorithm", optim::to_string(a)},
            {"objective", objective},
            {"max_evaluations", max_evaluations},
            {"seed", seed}};
  json sw = json::object();
  if (swarm.contains("pool_update")) sw["pool_update"] = swarm["pool_update"];
  if (a == optim::Algorithm::pclpso) {
    const int groups = swarm.value("groups", 2);
    sw["groups"] = groups;
    sw["agents_per_group"] = population / std::max(groups, 1);
    sw["exchange_period"] = swarm.value("exchange_period", 5);
  } else {
    sw["groups"] = 1;
    sw["agents_per_group"] = population;
    sw["exchange_period"] = swarm.value("exchange_period", 5);
  }
  j["swarm"] = sw;
  j["clpso"] = clpso;
  json p = pso, c = cmaes, g = ga;
  if (!p.contains("swarm_size")) p["swarm_size"] = population;
  if (!c.contains("lambda")) c["lambda"] = population;
  if (!g.contains("population")) g["population"] = population;
  j["pso"] = p;
  j["cmaes"] = c;
  j["ga"] = g;
  j["cfo"] = cfo;
  return j;
}

optim::RunConfig CompareConfig::run_config(optim::Algorithm a, std::uint64_t seed) const {
  ConfigReader r(run_config_json(a, seed), source);
  return optim::read_run_config(r);
}

CompareConfig parse_compare_config(const json& j, const std::string& source) {
  ConfigReader r(j, source);
  CompareConfig c;
  c.raw = j;
  c.source = source;

  if (r.has("algorithms")) {
    const json& v = r.raw("algorithms");
    if (!v.is_array() || v.empty()) r.fail("algorithms", "must be a non-empty array of algorithm names");
    std::set<std::string> seen;
    for (const auto& e : v) {
      if (!e.is_string()) r.fail("algorithms", "must hold strings (clpso, pclpso, pso, cmaes, ga, cfo)");
      const auto name = e.get<std::string>();
      try {
        c.algorithms.push_back(optim::parse_algorithm(name));
      } catch (const std::invalid_argument&) {
        r.fail("algorithms", "\"" + name + "\" is not one of clpso, pclpso, pso, cmaes, ga, cfo");
      }
      if (!seen.insert(name).second) r.fail("algorithms", "\"" + name + "\" is listed twice");
    }
  } else {
    c.algorithms = {optim::Algorithm::pclpso, optim::Algorithm::clpso, optim::Algorithm::pso,
                    optim::Algorithm::cmaes,  optim::Algorithm::ga,    optim::Algorithm::cfo};
  }
  if (r.has("seeds")) {
    std::vector<int> seeds;
    r.read("seeds", seeds, 0, 2147483647);
    if (seeds.empty()) r.fail("seeds", "must list at least one seed");
    std::set<int> uniq(seeds.begin(), seeds.end());
    if (uniq.size() != seeds.size()) r.fail("seeds", "must not repeat a seed");
    c.seeds.assign(seeds.begin(), seeds.end());
  }
  r.read("max_evaluations", c.max_evaluations, std::int64_t{1}, std::int64_t{1000000000});
  r.read("population", c.population, 2, 100000);
  r.read("workers", c.workers, 1, 64);
  r.read("failed_fitness", c.failed_fitness, -1e6, 1e6);
  if (!r.has("objective")) r.fail("objective", "is required (the objective block of a run config)");
  c.objective = object_block(r, "objective");
  {
    ConfigReader s = r.child("simulator");
    s.read("physics", c.physics, {"fast", "exact"});
    s.finish();
  }
  {
    c.swarm = object_block(r, "swarm");
    ConfigReader s(c.swarm, source, "swarm");
    int groups = 2, period = 5;
    std::string update = "per_iteration";
    s.read("groups", groups, 1, 1000);
    s.read("exchange_period", period, 1, 1000000);
    s.read("pool_update", update, {"immediate", "per_iteration"});
    s.finish();  // agents_per_group is population / groups, not a key of its own
    if (std::find(c.algorithms.begin(), c.algorithms.end(), optim::Algorithm::pclpso) != c.algorithms.end() &&
        c.population % groups != 0)
      r.fail("population", std::to_string(c.population) + " is not divisible by swarm.groups = " + std::to_string(groups));
  }
  c.clpso = object_block(r, "clpso");
  c.pso = object_block(r, "pso");
  c.cmaes = object_block(r, "cmaes");
  c.ga = object_block(r, "ga");
  c.cfo = object_block(r, "cfo");
  {
    ConfigReader p = r.child("protocol");
    auto& pr = c.protocol;
    p.read("trials", pr.trials, 0, 100000);
    p.read("distance", pr.distance, 0.5, 25.0);
    if (p.has("angles_deg")) {
      p.read("angles_deg", pr.angles_deg, -180.0, 180.0);
      if (pr.angles_deg.empty()) p.fail("angles_deg", "must list at least one angle");
    }
    p.read("time_limit", pr.time_limit, 1.0, 600.0);
    p.read("seed", pr.seed);
    p.read("fitness", pr.fitness);
    p.read("include_default", pr.include_default);
    p.finish();
  }
  r.finish();
  // Every run config must load (objective keys, per-algorithm parameters) before anything starts.
  for (const auto a : c.algorithms) c.run_config(a, c.seeds.front());
  return c;
}

CompareConfig load_compare_config(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot read");
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw ConfigError(file.string() + ": not valid JSON");
  return parse_compare_config(j, file.string());
}

}  // namespace gaitswarm::experiment
