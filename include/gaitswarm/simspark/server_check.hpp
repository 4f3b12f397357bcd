#pragma once
/// Is the server on the other end in the training profile? (docs/rcssserver3d.md)
///
/// Training, `eval` and `walk` need two things a stock rcssserver3d does not give: ground truth
/// in See (`mypos`, `myorien`: resets, distances and steering read them) and agent sync mode (a
/// cycle runs only once every agent has answered; without it a slow client loses cycles and a
/// fitness depends on the host's load). Without ground truth an episode would walk for its whole
/// time limit and report a distance of 0 m; so each check is made on the first frames after
/// connect() and a server that fails it is an error that names the fix.
///
///   simspark::Connection c(opt);
///   if (auto ec = c.connect()) ...;
///   if (auto problem = simspark::check_training_server(c)) { log(*problem); stop; }
///
/// The check answers every frame it reads with a bare `(syn)` (the robot keeps its joints still).

#include <chrono>
#include <optional>
#include <string>

#include "gaitswarm/simspark/connection.hpp"

namespace gaitswarm::simspark {

struct ServerCheckOptions {
  bool ground_truth = true;  ///< require mypos and myorien in See
  bool sync_mode = true;     ///< require agent sync mode (only checked if the connection uses it)
  /// Frames to read at most. The first See comes within 3 frames (vision every third cycle).
  int max_frames = 8;
  /// Sync probe: after this long without a reply of ours, a frame must not have come.
  std::chrono::milliseconds sync_probe{150};
};

/// What the check saw.
struct ServerCheckResult {
  bool ground_truth = false;       ///< a See with mypos and myorien came
  std::optional<bool> sync_mode;   ///< the server waited for our reply (unset: not probed)
  int frames = 0;                  ///< frames read
  std::string problem;             ///< empty if the server is fit for training
  bool ok() const noexcept { return problem.empty(); }
};

/// Reads frames from a connected `c` and checks them (see the file comment). A connection error
/// while checking is returned as the error code with `c.last_error()`; a server outside the
/// profile gives Errc::not_training_profile and `result.problem` says what is missing and how to
/// fix it.
std::error_code check_training_server(Connection& c, ServerCheckResult& result,
                                      const ServerCheckOptions& options = {});

}  // namespace gaitswarm::simspark
