# Whole-system tests: real `gaitswarm` processes (GAITSWARM_BINARY) over 127.0.0.1.
gaitswarm_test(gaitswarm_integration_tests
  SOURCES train_test.cpp gait_test.cpp compare_test.cpp status_page_test.cpp fault_test.cpp bad_input_test.cpp
  DEPS gaitswarm::common gaitswarm::net nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
add_dependencies(gaitswarm_integration_tests gaitswarm)
