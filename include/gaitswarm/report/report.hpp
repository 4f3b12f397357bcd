#pragma once
/// `gaitswarm report`: one self-contained HTML page about a run directory, with PNG plots made
/// by gnuplot in a folder next to it (docs/report.md).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitswarm/report/plots.hpp"
#include "gaitswarm/report/run_data.hpp"

namespace gaitswarm::report {

struct ReportOptions {
  std::filesystem::path run_dir;
  /// The HTML file; empty: RUN_DIR/report.html. Images go to the folder named like the file
  /// without its extension, next to it (RUN_DIR/report/).
  std::filesystem::path out;
  std::string gnuplot = "gnuplot";  ///< gnuplot executable (looked up in PATH)
};

struct ReportResult {
  std::filesystem::path html;
  std::filesystem::path image_dir;
  std::size_t evaluations = 0;
  std::size_t images = 0;
  std::vector<std::string> notes;
};

/// Renders the page of an already loaded run into `html` (images are referenced below
/// `image_dir_name`, relative to the page).
std::string render_page(const RunData& run, const PlotSet& plots, const std::string& image_dir_name);

/// Loads the run, makes the plots and writes the page. Throws InputError for unusable input,
/// std::runtime_error when gnuplot fails or a file cannot be written.
ReportResult write_report(const ReportOptions& options);

}  // namespace gaitswarm::report
