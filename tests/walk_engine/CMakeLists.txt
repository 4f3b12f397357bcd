set(_walk_test_sources lipm_test.cpp swing_test.cpp planner_test.cpp parameters_test.cpp engine_test.cpp
    navigation_test.cpp adapter_test.cpp)
set(_walk_test_deps gaitswarm::walk_engine nlohmann_json::nlohmann_json)
# The short in-process walk against the embedded simulator's World (tests may use sim; the
# walk engine library itself never does).
if(TARGET gaitswarm::sim)
  list(APPEND _walk_test_sources world_walk_test.cpp switch_test.cpp)
  list(APPEND _walk_test_deps gaitswarm::sim)
endif()
gaitswarm_test(gaitswarm_walk_engine_tests SOURCES ${_walk_test_sources} DEPS ${_walk_test_deps})

# `gaitswarm walk` end to end against a `gaitswarm sim` process over TCP.
if(TARGET gaitswarm)
  gaitswarm_test(gaitswarm_walk_engine_integration_tests SOURCES walk_cmd_test.cpp
                 DEPS gaitswarm::simspark nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
  add_dependencies(gaitswarm_walk_engine_integration_tests gaitswarm)
endif()
