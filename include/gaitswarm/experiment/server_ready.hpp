#pragma once
// Waiting for an external simulator (rcssserver3d, usually through scripts/rcssserver3d/launch)
// that `gaitswarm train` started, and checking it is in the training profile before any daemon
// spends time on it.
#include <sys/types.h>

#include <chrono>
#include <string>

namespace gaitswarm::experiment {

/// Connects one NAO to 127.0.0.1:`agent_port` (retrying while the server starts, at most
/// `timeout`, while process `pid` lives) and runs simspark::check_training_server on it. Throws
/// std::runtime_error naming `name`, the problem and its fix (server exited, never listened, no
/// ground truth, no sync mode).
void wait_training_server(const std::string& name, pid_t pid, int agent_port, std::chrono::seconds timeout);

}  // namespace gaitswarm::experiment
