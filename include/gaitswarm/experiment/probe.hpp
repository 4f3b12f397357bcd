#pragma once
/// `gaitswarm probe`: connects as one NAO to rcssserver3d (or `gaitswarm sim`), prints what it
/// senses once per simulated second and a summary (frames, See frames, ground truth, real-time
/// factor, largest tilt), then disconnects cleanly.

#include <string>
#include <vector>

namespace gaitswarm::experiment {

struct ProbeOptions {
  std::string host = "127.0.0.1";
  int port = 3100;
  int monitor_port = 0;       ///< monitor/trainer port to connect as well; 0: none
  int type = 0;               ///< robot type 0..4
  int cycles = 250;           ///< sense frames to receive after connecting
  bool sync = true;           ///< agent sync mode: answer every frame with (syn)
  int unum = 0;               ///< uniform number to ask for; 0: the lowest free
  std::string team = "probe";
  std::vector<double> beam;   ///< X Y DEG after init (team frame); empty: no beam
  int timeout_ms = 3000;      ///< connect and read deadline
};

/// Returns the exit code: 0 done, 1 when the server cannot be reached or a frame fails.
int run_probe(const ProbeOptions& options);

}  // namespace gaitswarm::experiment
