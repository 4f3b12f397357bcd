# World (physics) tests and the fidelity replay against rcssserver3d traces.
gaitswarm_test(gaitswarm_sim_tests
  SOURCES
    world_test.cpp
    world_fast_lcp_test.cpp
    world_fast_falls_test.cpp
    simulation_test.cpp
    monitor_test.cpp
    physics_fidelity_test.cpp
    trace_replay.cpp
  DEPS gaitswarm::sim nlohmann_json::nlohmann_json)
# The real `gaitswarm sim` process over TCP (fixture replay, robustness, killsim).
gaitswarm_test(gaitswarm_sim_server_tests
  SOURCES server_test.cpp
  DEPS gaitswarm::simspark nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
add_dependencies(gaitswarm_sim_server_tests gaitswarm)
