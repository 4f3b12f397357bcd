gaitswarm_test(gaitswarm_fitness_tests
  SOURCES support_polygon_test.cpp fall_test.cpp terms_test.cpp config_test.cpp
  DEPS gaitswarm::fitness nlohmann_json::nlohmann_json)
if(TARGET gaitswarm::walk_engine)
  gaitswarm_test(gaitswarm_fitness_episode_tests
    SOURCES steering_test.cpp protocol_test.cpp gait_files_test.cpp
    DEPS gaitswarm::fitness nlohmann_json::nlohmann_json)
  gaitswarm_test(gaitswarm_fitness_integration_tests
    SOURCES episode_integration_test.cpp
    DEPS gaitswarm::fitness gaitswarm::experiment nlohmann_json::nlohmann_json
    LABELS integration TIMEOUT 300)
  add_dependencies(gaitswarm_fitness_integration_tests gaitswarm)
endif()
