#pragma once
/// `gaitswarm train`: the whole training topology on this host (master, G swap daemons, K agents
/// per group, one simulator per agent for gaits), supervised: a process that dies is restarted
/// with --resume and the run goes on; Ctrl-C stops the master first (results so far are
/// written), then everything else. Layered learning (layered.hpp) runs one of these per stage.

#include <string>

namespace gaitswarm::experiment {

struct TrainOptions {
  std::string config;      ///< run config file (new run)
  std::string out;         ///< run directory; empty: runs/<UTC date>-<config name>
  std::string resume;      ///< continue the run in this directory (config is then ignored)
  std::string token_file;  ///< shared secret; empty: $GAITSWARM_TOKEN, else a new RUN/token
  std::string status;      ///< IP:PORT of the master's status page; empty: none
  int max_restarts = 50;   ///< restarts allowed per process
  std::string executable;  ///< the gaitswarm the processes run; empty: this executable
};

/// Trains one run to its end. Returns the exit code: 0 when the master finished cleanly, 1 when
/// it did not or a simulator is not in the training profile. Throws ConfigError for a bad config
/// (before anything is written) and std::runtime_error when the topology cannot be started.
/// Installs SIGINT/SIGTERM handlers for the run.
int run_train(const TrainOptions& options);

/// Whether a Ctrl-C (SIGINT/SIGTERM) reached run_train in this process (never cleared).
bool train_interrupted();

}  // namespace gaitswarm::experiment
