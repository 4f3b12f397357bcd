#pragma once
/// `gaitswarm compare`: the optimiser comparison of Tao et al. (2021), Figure 8 and Tables 2-3.
/// Every listed algorithm runs once per seed through the same ask-tell seam (optim::optimise)
/// on the same parallel evaluator (one own simulator per worker); the best-so-far traces, the
/// best walk per algorithm and the straight/turn test protocols on those walks are written to
/// the output directory. Ctrl-C stops at the next evaluation; what is done is written.

#include <string>

namespace gaitswarm::experiment {

struct CompareOptions {
  std::string config;   ///< compare config (configs/compare.json schema)
  std::string out;      ///< output directory; empty: runs/<UTC date>-compare
  bool replot = false;  ///< only redraw out's mean curves and figure from its curves.csv and summary.json
};

/// Runs the comparison. Returns 0 when done, 130 when interrupted (results so far written).
/// Throws ConfigError for a bad config, std::runtime_error when the evaluation cannot start.
/// Installs SIGINT/SIGTERM handlers for its duration.
int run_compare(const CompareOptions& options);

}  // namespace gaitswarm::experiment
