#pragma once
/// The fitness backend seam: how an agent turns a parameter vector into a cost.
///
/// Backends: the benchmark functions of gaitswarm::pso (objective.function = "sphere",
/// "rastrigin", ...) and the NAO episode backend (walk engine + fitness episode against a
/// simulator, objective.function = "gait"; src/agent_client/nao_backend.cpp).

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitswarm/problem/problem.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::agent_client {

/// Result of one evaluation.
struct Evaluation {
  double cost = 0.0;                      ///< lower is better (a maximised fitness is negated)
  std::map<std::string, double> metrics;  ///< extra measures (e.g. "fitness", "distance_m")
};

class FitnessBackend {
 public:
  virtual ~FitnessBackend() = default;
  /// Search box (the boundary rule) and initialisation range.
  virtual const pso::SearchBox& box() const = 0;
  virtual const pso::SearchBox& init_box() const = 0;
  /// One name per dimension (for best.json and the history CSV).
  virtual std::vector<std::string> parameter_names() const = 0;
  /// Evaluates `x` (size = box().dimension()). `seed` drives any randomness of the episode so a
  /// run can be replayed. Throws std::invalid_argument on a wrong size; a backend that cannot
  /// reach its simulator throws std::runtime_error (the agent reports and retries).
  virtual Evaluation evaluate(std::span<const double> x, std::uint64_t seed) = 0;
  /// What best.json records besides the values (units, robot type...); null if nothing.
  virtual nlohmann::json describe(std::span<const double>) const { return nullptr; }
  /// A known good point (the hand-tuned or previous stage's parameters) that particle 0 of
  /// group 0 starts from, so the run's first evaluation is the reference it must improve on;
  /// empty: every particle starts at random in init_box().
  virtual std::optional<pso::Point> start_point() const { return std::nullopt; }
};

/// Agent-side options that only matter for simulator backends.
struct SimulatorEndpoint {
  std::string host = "127.0.0.1";
  int port = 3100;          ///< SimSpark agent port
  int monitor_port = 3200;  ///< SimSpark monitor/trainer port
};

/// The backend the config names. Throws ConfigError for an unavailable backend.
std::unique_ptr<FitnessBackend> make_backend(const problem::TrainConfig& config,
                                             const SimulatorEndpoint& sim = {});

/// The description of the config's objective (box, init box, names, start point) without a
/// backend: benchmark functions by problem::describe_benchmark, the gait by its parameter table
/// and base walk. std::nullopt when it cannot be read on this host. Never throws. This is the
/// problem::Describer that the CLI hands to the master and swap daemons.
std::optional<problem::Description> describe_problem(const problem::TrainConfig& config) noexcept;

}  // namespace gaitswarm::agent_client
