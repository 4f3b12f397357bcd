#pragma once
/// One optimisation run, as described by configs/bench/*.json and used by `gaitswarm train`
/// (schema with examples: docs/pso.md). The single loader of that schema: plain values, library
/// gaitswarm::optim_config, which the daemons read without the optimisers
/// (make_optimizer.hpp, library gaitswarm::optim).
///
///   {
///     "algorithm": "pclpso",            // clpso | pclpso | pso | cmaes | ga | cfo
///     "objective": {"function": "rastrigin", "dimension": 10, "rotated": false,
///                   "rotation_seed": 0},  // function: a benchmark name, or "gait"
///     "max_evaluations": 30000,
///     "seed": 1,
///     "swarm": {"groups": 4, "agents_per_group": 10, "exchange_period": 50,
///               "pool_update": "per_iteration"},
///     "clpso": {...ClpsoParams...}, "pso": {...}, "cmaes": {...}, "ga": {...}, "cfo": {...}
///   }
///
/// "gait" objectives also take "parameter_space" (a walk parameter table in configs/walk/; its
/// bounds become the search box), "base" (the walk config particles overlay), "fitness" (the
/// F1/F2 episode config) and "init_spread"; they are maximised (fitness negated at the seam).
/// Relative paths are looked up in the working directory, then in the configs directory
/// (walk_engine::find_config_dir()) with a leading "configs/" removed.

#include <cstdint>
#include <filesystem>
#include <string>

#include "gaitswarm/optim/params.hpp"
#include "gaitswarm/pso/params.hpp"
#include "gaitswarm/pso/swarm.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm {
class ConfigReader;
}

namespace gaitswarm::optim {

enum class Algorithm { clpso, pclpso, pso, cmaes, ga, cfo };
std::string to_string(Algorithm a);
/// Throws std::invalid_argument on an unknown name.
Algorithm parse_algorithm(const std::string& name);

struct ObjectiveConfig {
  std::string function = "sphere";  ///< benchmark name (pso::FunctionKind) or "gait"
  int dimension = 10;               ///< [1, 1000]; ignored for gait (the table decides)
  bool rotated = false;
  std::uint64_t rotation_seed = 0;
  std::string parameter_space;      ///< gait only: path of the walk parameter table
  std::string base = "configs/walk/default.json";     ///< gait only: walk config the particles overlay
  std::string fitness = "configs/fitness/f1.json";    ///< gait only: fitness/episode config (F1 or F2)
  /// gait only: particles start in base +- init_spread x (upper - lower), clipped to the bounds
  /// (layered learning starts from the hand-tuned or the previous stage's parameters); 1 = whole box.
  double init_spread = 0.15;
  /// gait only: layered learning's switch. Episodes walk with the base while going straight and
  /// with the candidate while turning, switched while walking (fitness::GaitSwitch), so stage 2
  /// optimises the turning set together with the transition from the stage-1 set.
  bool switch_from_base = false;
  /// gait only, with switch_from_base: turn request (rad/s) above which the candidate (turning)
  /// set is used, back to the base below half of it; and the blending time of each switch.
  double switch_turn_rate = 0.3;
  double switch_blend_s = 0.5;
  bool is_gait() const { return function == "gait"; }
  /// The user's sense of the objective: a gait's fitness is maximised (cost = -fitness,
  /// pso::to_cost), a benchmark function's cost minimised.
  pso::Sense sense() const { return is_gait() ? pso::Sense::maximise : pso::Sense::minimise; }
};

struct RunConfig {
  Algorithm algorithm = Algorithm::pclpso;
  ObjectiveConfig objective;
  std::int64_t max_evaluations = 30000;  ///< [1, 1e12]
  std::uint64_t seed = 1;
  pso::Topology topology{4, 10, 50};     ///< "swarm"; clpso forces groups = 1
  pso::PoolUpdate pool_update = pso::PoolUpdate::per_iteration;
  pso::ClpsoParams clpso;
  PsoParams pso;
  CmaesParams cmaes;
  GaParams ga;
  CfoParams cfo;
};

/// Reads a run config; unknown keys anywhere are errors. Throws ConfigError naming file and key.
RunConfig read_run_config(ConfigReader& r);
RunConfig load_run_config(const std::filesystem::path& file);

}  // namespace gaitswarm::optim
