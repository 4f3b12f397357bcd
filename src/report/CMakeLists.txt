# `gaitswarm report`: HTML page of a run directory, plots by gnuplot (docs/report.md).
# Reads the run files itself (tolerant of unfinished runs), so it needs no daemon area; pso only
# for the cost sign (pso::from_cost).
gaitswarm_library(report
  SOURCES csv.cpp html.cpp telemetry.cpp run_data.cpp plots.cpp report.cpp
  DEPS gaitswarm::pso gaitswarm::common nlohmann_json::nlohmann_json)
# Lets the CLI tell whether this area is linked (see src/cli/report_cmd.cpp).
target_compile_definitions(gaitswarm_report PUBLIC GAITSWARM_HAVE_REPORT=1)
