#pragma once
/// The report's figures: data files and one gnuplot script written into the image folder, then
/// gnuplot (pngcairo terminal) run once to make the PNG files.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitswarm/report/run_data.hpp"

namespace gaitswarm::report {

/// One PNG file in the image folder.
struct Figure {
  std::string file;     ///< file name inside the image folder
  std::string caption;  ///< plain text (escaped when put on the page)
  std::size_t points = 0;  ///< data points drawn (the page records it as data-points)
};

struct PlotSet {
  std::vector<Figure> fitness;     ///< best-so-far overall with raw evaluations; per group
  std::vector<Figure> parameters;  ///< one per parameter: best-so-far value over evaluations
  std::vector<Figure> gait;        ///< COM/ZMP, swing foot, walked path (from telemetry)
  std::vector<std::string> notes;  ///< figures left out and why
};

/// Quotes `text` as a gnuplot single-quoted string ('' for a quote, newlines become spaces).
std::string gnuplot_quote(const std::string& text);

/// Runs `gnuplot SCRIPT` in `dir`, its output (stdout and stderr) going to dir/gnuplot.log; the
/// one way gaitswarm draws a figure. Throws std::runtime_error if gnuplot cannot be started or
/// fails (the message includes the end of its output).
void run_gnuplot(const std::string& gnuplot, const std::filesystem::path& dir, const std::string& script = "plot.gp");

/// Writes the data files and plot.gp into `dir` (created if needed) and runs `gnuplot`.
/// Throws std::runtime_error if gnuplot cannot be started, fails, or a PNG is missing after it;
/// the message includes the end of gnuplot's output (kept in dir/gnuplot.log).
PlotSet make_plots(const RunData& run, const std::filesystem::path& dir, const std::string& gnuplot);

}  // namespace gaitswarm::report
