#pragma once
/// The configuration of a distributed training run, shared by master, swap and agent daemons.
///
/// It is a run config of gaitswarm/optim/run_config.hpp (configs/bench/*.json; loaded by that
/// single loader, unknown keys rejected) plus one optional section read here:
///
///   "distributed": {
///     "eval_cost_ms": 0,      // artificial CPU cost added to every evaluation [0, 60000] ms
///     "target_cost": -1e300,  // stop when the best cost <= this (optional)
///     "wall_time_s": 0,       // stop after this wall time, 0 = no limit [0, 1e7] s
///     "retry_s": 30,          // how long a daemon keeps reconnecting to its upstream [1, 86400] s
///     "straggler_deadline_s": 0 // a report overdue this long is evaluated by another agent of
///                             // the group; 0 = automatic (4 x median evaluation time, >= 1 s) [0, 86400] s
///   }
///
/// Gait runs also read an optional "simulator" section (used by `gaitswarm train`, which starts
/// one simulator per agent: in sync mode a server steps only when every connected agent has
/// replied, so agents sharing one would wait for each other between evaluations):
///
///   "simulator": {
///     "physics": "exact",     // gaitswarm sim --physics: exact | fast (screening only)
///     "rcssserver3d": ""      // path of an rcssserver3d binary to start instead of gaitswarm sim
///   }
///
/// The fitness backend is chosen by "objective.function": a benchmark name -> function backend,
/// "gait" -> the NAO episode backend (fitness_backend.hpp).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gaitswarm/optim/run_config.hpp"

namespace gaitswarm::problem {

struct DistributedOptions {
  double eval_cost_ms = 0.0;          ///< busy CPU time added per evaluation (benchmarks), ms
  std::optional<double> target_cost;  ///< stop criterion on the best cost (lower is better)
  double wall_time_s = 0.0;           ///< stop criterion on wall time; 0 = none
  double retry_s = 30.0;              ///< reconnect window towards the upstream daemon
  /// How long the swap waits for a particle's report before another agent of the group
  /// evaluates that particle in its place (docs/training.md, "Stragglers"); 0 = automatic.
  double straggler_deadline_s = 0.0;
};

struct SimulatorOptions {
  std::string physics = "exact";  ///< of the embedded simulator: "exact" (transfers) or "fast"
  std::string rcssserver3d;      ///< non-empty: start this binary (--agent-port, --server-port) instead
};

struct TrainConfig {
  nlohmann::json raw;  ///< the whole config object as read (sent verbatim in `params`)
  optim::RunConfig run;
  DistributedOptions distributed;
  SimulatorOptions simulator;

  int groups() const { return run.topology.groups; }
  int agents_per_group() const { return run.topology.agents_per_group; }
  int exchange_period() const { return run.topology.exchange_period; }
  /// Iterations of the inertia schedule: max_evaluations / (groups * agents), >= 1.
  std::int64_t max_iterations() const;
};

/// Parses a config object; `source` names it in errors. Throws ConfigError (bad keys, values,
/// or an algorithm other than clpso/pclpso).
TrainConfig parse_train_config(const nlohmann::json& j, const std::string& source);
/// Reads and parses a file. Throws ConfigError.
TrainConfig load_train_config(const std::filesystem::path& file);

}  // namespace gaitswarm::problem
