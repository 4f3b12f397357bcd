#pragma once
// The configuration of `gaitswarm compare` (configs/compare.json): which optimisers, which seeds,
// the budget per run, the shared objective and the final test protocols. Read strictly (unknown
// keys are errors naming the key); each algorithm's run config is built from it and validated by
// the single run-config loader (optim::read_run_config) before anything starts.
//
//   {
//     "algorithms": ["pclpso", "clpso", "pso", "cmaes", "ga", "cfo"],  // default: all six
//     "seeds": [1, 2, 3],          // one run per algorithm and seed
//     "max_evaluations": 600,      // budget per run
//     "population": 10,            // pso.swarm_size, cmaes.lambda, ga.population, CLPSO swarm size
//     "swarm": {"groups": 2, "exchange_period": 5, "pool_update": "per_iteration"},  // pclpso
//     "objective": {...},          // the objective block of configs/straight.json
//     "workers": 2,                // parallel evaluators (one simulator each)
//     "failed_fitness": -10,       // fitness of an evaluation that produced none (reset failed)
//     "simulator": {"physics": "exact"},
//     "clpso": {...}, "pso": {...}, "cmaes": {...}, "ga": {...}, "cfo": {...},  // overrides
//     "protocol": {"trials": 20, "distance": 15, "angles_deg": [30, 45, 60, 90],
//                  "time_limit": 60, "seed": 1, "fitness": "configs/fitness/f1.json",
//                  "include_default": true}
//   }
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitswarm/optim/run_config.hpp"

namespace gaitswarm::experiment {

struct CompareProtocol {
  int trials = 20;                           ///< per protocol and angle, [0, 100000]; 0 = no test
  double distance = 15.0;                    ///< m, straight distance and turn target distance
  std::vector<double> angles_deg{30, 45, 60, 90};
  double time_limit = 60.0;                  ///< s per trial
  std::uint64_t seed = 1;                    ///< trial seeds (the same for every algorithm)
  std::string fitness = "configs/fitness/f1.json";  ///< episode config of the test trials
  bool include_default = true;               ///< also test the base walk (the reference)
};

struct CompareConfig {
  nlohmann::json raw;                 ///< the file as read
  std::string source;                 ///< file name for messages
  std::vector<optim::Algorithm> algorithms;
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::int64_t max_evaluations = 600;
  int population = 10;
  int workers = 2;
  /// Fitness given to an evaluation without a result (the robot could not be reset into the
  /// walk's stance twice, or the simulator was lost three times); gait only.
  double failed_fitness = -10.0;
  std::string physics = "exact";
  CompareProtocol protocol;
  nlohmann::json objective;           ///< verbatim, validated through read_run_config

  /// The run config of one algorithm and seed (validated). Throws ConfigError.
  optim::RunConfig run_config(optim::Algorithm a, std::uint64_t seed) const;
  /// The JSON that run_config() parses (recorded in best_<algorithm>.json).
  nlohmann::json run_config_json(optim::Algorithm a, std::uint64_t seed) const;
  bool is_gait() const;

  // per-algorithm blocks and the pclpso swarm block, verbatim
  nlohmann::json swarm, clpso, pso, cmaes, ga, cfo;
};

/// Reads and validates a compare config. Throws ConfigError naming the file and key.
CompareConfig load_compare_config(const std::filesystem::path& file);
CompareConfig parse_compare_config(const nlohmann::json& j, const std::string& source);

}  // namespace gaitswarm::experiment
