#pragma once
/// `gaitswarm history RUN_DIR`: merges the swap daemons' evaluation journals
/// (evaluations_g<G>.jsonl) found in RUN_DIR into RUN_DIR/history.csv, the file `gaitswarm train`
/// writes when a run ends. For runs whose roles were started by hand (docs/cluster.md): every
/// group's journal copied from its swap's --state-dir into the master's --out.

#include <string>

namespace gaitswarm::experiment {

struct HistoryOptions {
  std::string run_dir;  ///< the master's --out, holding every group's journal
  std::string config;   ///< run config; empty: the one in RUN_DIR/best.json, else RUN_DIR/config.json
};

/// Writes RUN_DIR/history.csv. Returns 0. Throws ConfigError when RUN_DIR is not a directory,
/// no config is found or a group's journal is missing (its evaluations would be lost silently).
int run_history(const HistoryOptions& options);

}  // namespace gaitswarm::experiment
