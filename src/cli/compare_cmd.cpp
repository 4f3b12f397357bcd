// `gaitswarm compare CONFIG [--out DIR]`: options -> experiment::run_compare
// (src/experiment/compare.cpp): the optimiser comparison of Tao et al. (2021), Figure 8 and
// Tables 2-3.
#include <memory>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/compare.hpp"

namespace gaitswarm::cli {

void add_compare(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<experiment::CompareOptions>();
  auto* sub = app.add_subcommand(
      "compare", "compare optimisers on one objective (Figure 8, Tables 2-3 of the paper): curves, best walks, test protocols");
  sub->add_option("config", a->config, "compare config (configs/compare.json)")->required();
  sub->add_option("--out", a->out, "output directory (default runs/<date>-compare)");
  sub->add_flag("--replot", a->replot, "only redraw DIR's mean curves and figure from its curves.csv and summary.json");
  sub->footer("Exit status: 0 done, 1 error, 2 configuration error, 130 interrupted (results so far written).");
  sub->callback([a, &exit_code] { exit_code = experiment::run_compare(*a); });
}

}  // namespace gaitswarm::cli
