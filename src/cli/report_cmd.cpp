// `gaitswarm report RUN_DIR [--out FILE.html]`: one HTML page about a run directory with plots
// made by gnuplot (docs/report.md). Bad input (not a run directory, malformed files) exits 2.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#if GAITSWARM_HAVE_REPORT
#include "gaitswarm/report/csv.hpp"
#include "gaitswarm/report/report.hpp"
#endif

namespace gaitswarm::cli {

#if GAITSWARM_HAVE_REPORT
void add_report(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<report::ReportOptions>();
  auto* sub = app.add_subcommand("report", "HTML report of a run directory: fitness and parameter plots, top evaluations");
  sub->add_option("run_dir", opt->run_dir, "run directory written by `gaitswarm train --out DIR`");
  sub->add_option("--out", opt->out, "HTML file (default RUN_DIR/report.html; images in the folder FILE without .html)");
  sub->add_option("--gnuplot", opt->gnuplot, "gnuplot executable")->capture_default_str();
  sub->callback([opt, &exit_code] {
    if (opt->run_dir.empty()) {
      std::cerr << "gaitswarm report: give the run directory: gaitswarm report RUN_DIR [--out FILE.html]\n";
      exit_code = 2;
      return;
    }
    try {
      const auto res = report::write_report(*opt);
      std::cout << res.html.string() << "\n";
      exit_code = 0;
    } catch (const report::InputError& e) {
      std::cerr << "gaitswarm report: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}
#else
// The report area is not part of this build (src/CMakeLists.txt does not list it yet).
void add_report(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("report", "(not available in this build: the report area is not built)");
  sub->allow_extras();
  sub->callback([&exit_code] {
    std::cerr << "gaitswarm report: not available in this build (the report area is not built)\n";
    exit_code = 3;
  });
}
#endif

}  // namespace gaitswarm::cli
