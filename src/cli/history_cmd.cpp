// `gaitswarm history RUN_DIR`: options -> experiment::run_history (src/experiment/history.cpp),
// the groups' evaluation journals of a run directory merged into history.csv.
#include <memory>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/history.hpp"

namespace gaitswarm::cli {

void add_history(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<experiment::HistoryOptions>();
  auto* sub = app.add_subcommand("history", "merge the groups' evaluation journals of a run directory into history.csv");
  sub->add_option("run_dir", a->run_dir, "the master's --out, holding every group's evaluations_g<G>.jsonl")->required();
  sub->add_option("--config", a->config, "run config (default: the one recorded in RUN_DIR/best.json)");
  sub->callback([a, &exit_code] { exit_code = experiment::run_history(*a); });
}

}  // namespace gaitswarm::cli
