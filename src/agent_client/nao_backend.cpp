#include "agent_client/nao_backend.hpp"

#include <algorithm>
#include <chrono>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/fitness/backend.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::agent_client {

namespace fs = std::filesystem;

fs::path resolve_config_path(const std::string& path) {
  const fs::path p(path);
  if (fs::exists(p)) return p;
  if (p.is_absolute()) throw ConfigError(path + ": no such file");
  fs::path rel = p;
  if (auto it = p.begin(); it != p.end() && *it == "configs") {
    rel.clear();
    for (++it; it != p.end(); ++it) rel /= *it;
  }
  fs::path dir;
  try {
    dir = walk_engine::find_config_dir();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": not found in the working directory, and " + e.what());
  }
  if (fs::exists(dir / rel)) return dir / rel;
  throw ConfigError(path + ": not found in the working directory nor in " + dir.string());
}

namespace {

/// The base walk of a gait objective. A walk config ({optimised, fixed}) is read as it is; a
/// training result (best.json: {parameters, describe.base}) overlays its parameters on the
/// base it was trained from (describe.base, else configs/walk/default.json), so that layered
/// learning keeps the fixed parameters of stage 1 in stage 2.
walk_engine::WalkParameters load_base(const std::string& path, const std::vector<walk_engine::ParameterSpec>& table,
                                      int depth = 0) {
  const fs::path file = resolve_config_path(path);
  ConfigReader r = ConfigReader::from_file(file);
  const nlohmann::json& j = r.json();
  walk_engine::WalkParameters under{};
  if (j.is_object() && j.contains("parameters")) {
    if (depth > 8) throw ConfigError(file.string() + ": describe.base chain is too long (a loop?)");
    std::string below = "configs/walk/default.json";
    if (auto d = j.find("describe"); d != j.end() && d->is_object() && d->contains("base") && d->at("base").is_string())
      below = d->at("base").get<std::string>();
    under = load_base(below, table, depth + 1);
  }
  return walk_engine::load_walk_parameter_file(file, under, table);
}

class NaoEpisodeBackend final : public FitnessBackend {
 public:
  NaoEpisodeBackend(const TrainConfig& config, const SimulatorEndpoint& sim)
      : table_(walk_engine::load_parameter_table(resolve_config_path(config.run.objective.parameter_space))),
        base_(load_base(config.run.objective.base, table_)),
        backend_(runner_options(config, sim, base_), base_, table_),
        base_file_(config.run.objective.base) {
    if (const auto& obj = config.run.objective; obj.switch_from_base)
      switch_ = {{"turn_rate", obj.switch_turn_rate}, {"blend_s", obj.switch_blend_s}};
    const auto names = walk_engine::table_names(table_);
    const std::vector<double> start = walk_engine::to_vector(base_, table_);
    const double spread = config.run.objective.init_spread;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto spec = std::find_if(table_.begin(), table_.end(), [&](const auto& s) { return s.name == names[i]; });
      box_.lower.push_back(spec->lower);
      box_.upper.push_back(spec->upper);
      const double half = spread * (spec->upper - spec->lower);
      init_.lower.push_back(std::max(spec->lower, start[i] - half));
      init_.upper.push_back(std::min(spec->upper, start[i] + half));
      units_[names[i]] = spec->unit;
    }
  }

  const pso::SearchBox& box() const override { return box_; }
  const pso::SearchBox& init_box() const override { return init_; }
  std::vector<std::string> parameter_names() const override { return walk_engine::table_names(table_); }

  Evaluation evaluate(std::span<const double> x, std::uint64_t seed) override {
    // fitness::EvaluationError (reset failed twice, simulator lost) propagates: the agent
    // reports it and evaluates again; it is never turned into a fitness.
    fitness::NaoEvaluation r = backend_.evaluate(x, seed);
    Evaluation e;
    e.cost = -r.fitness;
    e.metrics = std::move(r.metrics);
    return e;
  }

  std::optional<pso::Point> start_point() const override {
    const std::vector<double> v = walk_engine::to_vector(base_, table_);
    return pso::Point(v.begin(), v.end());
  }

  nlohmann::json describe(std::span<const double> x) const override {
    if (x.size() != box_.dimension()) return nullptr;
    nlohmann::json units = units_;
    nlohmann::json d = {{"units", units}, {"robot_type", base_.robot_type}, {"base", base_file_}};
    // The switch this set was trained with (the base is then the straight set).
    if (!switch_.is_null()) d["switch"] = switch_;
    return d;
  }

 private:
  static fitness::RunnerOptions runner_options(const TrainConfig& config, const SimulatorEndpoint& sim,
                                               const walk_engine::WalkParameters& base) {
    auto ro = fitness::make_runner_options(fitness::load_fitness_config(resolve_config_path(config.run.objective.fitness)),
                                           base.robot_type, sim.host, sim.port, sim.monitor_port);
    const auto& obj = config.run.objective;
    if (obj.switch_from_base) ro.gait_switch = fitness::GaitSwitch{base, obj.switch_turn_rate, obj.switch_blend_s};
    return ro;
  }

  std::vector<walk_engine::ParameterSpec> table_;
  walk_engine::WalkParameters base_;
  fitness::NaoFitnessBackend backend_;
  pso::SearchBox box_, init_;
  std::string base_file_;
  nlohmann::json switch_;  ///< {turn_rate, blend_s} with switch_from_base, else null
  std::map<std::string, std::string> units_;
};

}  // namespace

std::unique_ptr<FitnessBackend> make_nao_backend(const TrainConfig& config, const SimulatorEndpoint& sim) {
  try {
    return std::make_unique<NaoEpisodeBackend>(config, sim);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("gait objective: ") + e.what());
  }
}

}  // namespace gaitswarm::agent_client
