#include "agent_client/nao_backend.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <string>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/fitness/backend.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::agent_client {


namespace {

/// The box of the optimised parameters from the table, the init box `spread` x (upper - lower)
/// around the base walk (clipped to the box), their names, the base walk as start point; as
/// details their units, the base's robot type and file, and the switch it is trained with.
problem::Description gait_description(const optim::ObjectiveConfig& obj, const std::vector<walk_engine::ParameterSpec>& table,
                                      const walk_engine::WalkParameters& base) {
  const double spread = obj.init_spread;
  problem::Description d;
  d.names = walk_engine::table_names(table);  // the 13 of Table 1, then any extension rows
  const std::vector<double> start = walk_engine::to_vector(base, table);
  for (std::size_t i = 0; i < d.names.size(); ++i) {
    const auto spec = std::find_if(table.begin(), table.end(), [&](const auto& s) { return s.name == d.names[i]; });
    d.box.lower.push_back(spec->lower);
    d.box.upper.push_back(spec->upper);
    const double half = spread * (spec->upper - spec->lower);
    d.init_box.lower.push_back(std::max(spec->lower, start[i] - half));
    d.init_box.upper.push_back(std::min(spec->upper, start[i] + half));
  }
  d.start_point = pso::Point(start.begin(), start.end());
  std::map<std::string, std::string> units;
  for (const auto& name : d.names)
    units[name] = std::find_if(table.begin(), table.end(), [&](const auto& s) { return s.name == name; })->unit;
  d.details = {{"units", units}, {"robot_type", base.robot_type}, {"base", obj.base}};
  // The switch this set was trained with (the base is then the straight set).
  if (obj.switch_from_base) d.details["switch"] = {{"turn_rate", obj.switch_turn_rate}, {"blend_s", obj.switch_blend_s}};
  return d;
}

class NaoEpisodeBackend final : public FitnessBackend {
 public:
  NaoEpisodeBackend(const problem::TrainConfig& config, const SimulatorEndpoint& sim)
      : table_(walk_engine::load_parameter_table(fitness::resolve_config_path(config.run.objective.parameter_space))),
        base_(fitness::load_gait_file(config.run.objective.base, table_)),
        backend_(runner_options(config, sim, base_), base_, table_),
        problem_(gait_description(config.run.objective, table_, base_)) {}

  const pso::SearchBox& box() const override { return problem_.box; }
  const pso::SearchBox& init_box() const override { return problem_.init_box; }
  std::vector<std::string> parameter_names() const override { return problem_.names; }

  Evaluation evaluate(std::span<const double> x, std::uint64_t seed) override {
    // fitness::EvaluationError (reset failed twice, simulator lost) propagates: the agent
    // reports it and evaluates again; it is never turned into a fitness.
    fitness::NaoEvaluation r = backend_.evaluate(x, seed);
    Evaluation e;
    e.cost = pso::to_cost(pso::Sense::maximise, r.fitness);
    e.metrics = std::move(r.metrics);
    return e;
  }

  std::optional<pso::Point> start_point() const override { return problem_.start_point; }

  nlohmann::json describe(std::span<const double> x) const override {
    return problem_.describe(x);
  }

 private:
  static fitness::RunnerOptions runner_options(const problem::TrainConfig& config, const SimulatorEndpoint& sim,
                                               const walk_engine::WalkParameters& base) {
    auto ro = fitness::make_runner_options(fitness::load_fitness_config(fitness::resolve_config_path(config.run.objective.fitness)),
                                           base.robot_type, sim.host, sim.port, sim.monitor_port);
    const auto& obj = config.run.objective;
    if (obj.switch_from_base) ro.gait_switch = fitness::GaitSwitch{base, obj.switch_turn_rate, obj.switch_blend_s};
    return ro;
  }

  std::vector<walk_engine::ParameterSpec> table_;
  walk_engine::WalkParameters base_;
  fitness::NaoFitnessBackend backend_;
  problem::Description problem_;
};

}  // namespace

problem::Description describe_gait(const problem::TrainConfig& config) {
  const auto& obj = config.run.objective;
  try {
    const auto table = walk_engine::load_parameter_table(fitness::resolve_config_path(obj.parameter_space));
    return gait_description(obj, table, fitness::load_gait_file(obj.base, table));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("gait objective: ") + e.what());
  }
}

std::unique_ptr<FitnessBackend> make_nao_backend(const problem::TrainConfig& config, const SimulatorEndpoint& sim) {
  try {
    return std::make_unique<NaoEpisodeBackend>(config, sim);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("gait objective: ") + e.what());
  }
}

}  // namespace gaitswarm::agent_client
