#pragma once
/// `gaitswarm eval`: the paper's test protocols (Tao et al. 2021 Tables 2 and 3) for one gait,
/// trial by trial on one simulator. Without a host it starts its own `gaitswarm sim --training`
/// (OwnSimulator) on free ports and stops it after.

#include <cstdint>
#include <string>
#include <vector>

namespace gaitswarm::experiment {

struct EvalOptions {
  std::string params_file;           ///< gait parameter file (fitness::load_gait_file); empty: default walk
  std::string straight_params_file;  ///< second set, used while walking straight; empty: none
  double switch_blend_s = 0.5;       ///< s of blending at a parameter-set switch
  double switch_turn_rate = 0.3;     ///< turn request (rad/s) above which params_file is used
  bool rate_given = false, blend_given = false;  ///< else the switch params_file was trained with
  std::string table_file;            ///< optimised parameters' table; empty: configs/walk/parameters.json
  std::string fitness_file;          ///< episode config; empty: configs/fitness/f1.json
  std::string protocol = "straight"; ///< "straight" or "turn"
  int trials = 100;                  ///< per angle for the turn protocol
  std::vector<double> angles_deg{30, 45, 60, 90};
  std::string host;                  ///< simulator host; empty: an own simulator
  int port = 3100;
  int monitor_port = 3200;
  std::string json_file, csv_file;   ///< summary JSON, one CSV line per trial; empty: not written
  std::uint64_t seed = 1;            ///< seed of the trial seeds (fitness::protocol_trials)
  double time_limit = 60.0;          ///< s per trial
  double distance = 15.0;            ///< m, straight distance / turn target distance
  std::string physics = "exact";     ///< of the own simulator
};

/// Runs the protocol, prints its table on stdout and a progress line on stderr. Returns the exit
/// code: 0 done, 1 when the simulator cannot be reached or is lost. Throws ConfigError for a bad
/// file or option.
int run_eval(const EvalOptions& options);

}  // namespace gaitswarm::experiment
