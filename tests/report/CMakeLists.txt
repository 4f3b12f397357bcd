# Unit tests of the report area (CSV, escaping, run reading, page) and the whole command on a
# real training run rendered by headless Chromium (label integration).
gaitswarm_test(gaitswarm_report_tests
  SOURCES csv_test.cpp html_test.cpp run_data_test.cpp
  DEPS gaitswarm::report)
gaitswarm_test(gaitswarm_report_integration_tests
  SOURCES report_integration_test.cpp
  DEPS gaitswarm::common nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
add_dependencies(gaitswarm_report_integration_tests gaitswarm)
