#pragma once
/// `gaitswarm walk`: one NAO walks with a parameter file against a simulator over TCP (a real
/// rcssserver3d or `gaitswarm sim`) and reports distance, time, speed and falls, falls by the
/// rule of the fitness episodes (fitness::FallDetector), so that `walk` and `eval` agree.
///
/// Without a host it starts its own `gaitswarm sim --training` (OwnSimulator) and stops it at the
/// end. Without params it walks configs/walk/default.json, found by walk_engine::find_config_dir().

#include <string>

namespace gaitswarm::experiment {

struct WalkOptions {
  std::string params, table;  ///< gait parameter file, parameter table; empty: the defaults
  double forward = 1.0, side = 0, turn = 0;  ///< requests: m/s, m/s (+ = left), rad/s (+ = left)
  double distance = 5.0, time = 120.0;       ///< stop after this distance (m) or walking time (s)
  std::string host;                          ///< empty: an own simulator
  int port = 3100, monitor_port = 3200;
  int type = -1;                             ///< robot type; -1: the parameter file's
  double start_x = -8.0, start_y = 0.0, start_yaw_deg = 0.0;  ///< beam (team frame)
  std::string json;                          ///< result JSON; empty: not written
  std::string physics = "exact";             ///< of the own simulator
  std::string telemetry;                     ///< walk_telemetry.csv; empty: not written
};

/// Walks, prints the result line on stdout. Returns the exit code: 0 walked, 4 fell, 1 when the
/// simulator cannot be reached or is not in the training profile. Throws ConfigError for a bad
/// file.
int run_walk(const WalkOptions& options);

}  // namespace gaitswarm::experiment
