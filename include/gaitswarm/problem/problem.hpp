#pragma once
/// What a training run searches: the problem description the daemons check incoming positions
/// against and name results with, without the machinery that evaluates a point.
///
///   problem::Describer describe = problem::describe_benchmark;   // or agent_client::describe_problem
///   if (auto d = describe(config)) check(d->box.contains(x));
///
/// Benchmark functions of gaitswarm::pso are described here; the gait objective needs the walk
/// parameter table, so its describer lives above (agent_client::describe_problem) and is handed
/// to the daemons by whoever starts them.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::problem {

struct Description {
  pso::SearchBox box;                     ///< the boundary rule: evaluated points lie in it
  pso::SearchBox init_box;                ///< where particles are initialised
  std::vector<std::string> names;         ///< one per dimension (best.json, history CSV)
  std::optional<pso::Point> start_point;  ///< a known good point particle 0 starts from, if any
  /// What best.json records of a point of the box besides its values ("describe": units,
  /// robot type, base walk...); null: nothing.
  nlohmann::json details;

  /// `details` for a point of the box's dimension, null for any other.
  nlohmann::json describe(std::span<const double> x) const {
    return x.size() == box.dimension() ? details : nlohmann::json(nullptr);
  }
};

/// The description of a config's objective; std::nullopt when it cannot be described here (an
/// objective this describer does not know, a file missing on this host). Never throws.
using Describer = std::function<std::optional<Description>(const TrainConfig&)>;

/// The description of a benchmark-function objective (objective.function names a
/// pso::FunctionKind): its box and init box, names x0..x(D-1), no start point. std::nullopt for
/// any other objective ("gait") or bad benchmark settings. Never throws.
std::optional<Description> describe_benchmark(const TrainConfig& config) noexcept;

/// Names x0..x(D-1).
std::vector<std::string> default_names(std::size_t dimension);

}  // namespace gaitswarm::problem
