# `gaitswarm report`: HTML page of a run directory, plots by gnuplot (docs/report.md), and the
# files of `gaitswarm compare` from plain records (compare_output.cpp). Reads the run files itself
# (tolerant of unfinished runs), so it needs no daemon area; pso only for the cost sign
# (pso::from_cost) and the best-entry type.
gaitswarm_library(report
  SOURCES csv.cpp html.cpp telemetry.cpp run_data.cpp plots.cpp report.cpp compare_output.cpp
  DEPS gaitswarm::pso gaitswarm::common nlohmann_json::nlohmann_json)
# Lets the CLI tell whether this area is linked (see src/cli/report_cmd.cpp).
target_compile_definitions(gaitswarm_report PUBLIC GAITSWARM_HAVE_REPORT=1)
