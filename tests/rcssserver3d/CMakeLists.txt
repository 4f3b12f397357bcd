# Opt-in stage against a real rcssserver3d: with GAITSWARM_RCSSSERVER3D naming a launcher
# (scripts/rcssserver3d/launch) every public fixture trace is replayed against a fresh server
# and probe, walk, eval and a short train run against servers of their own; without it every
# test skips and says how to run it (CI has no server). Label: rcssserver3d.
#   GAITSWARM_RCSSSERVER3D=scripts/rcssserver3d/launch ctest --test-dir build/release -L rcssserver3d
if(TARGET gaitswarm AND TARGET gaitswarm::sim)
  gaitswarm_test(gaitswarm_rcssserver3d_tests
    SOURCES replay_test.cpp commands_test.cpp train_test.cpp ${PROJECT_SOURCE_DIR}/tests/sim/trace_replay.cpp
    DEPS gaitswarm::sim gaitswarm::simspark nlohmann_json::nlohmann_json
    LABELS rcssserver3d integration
    TIMEOUT 600)
  add_dependencies(gaitswarm_rcssserver3d_tests gaitswarm)
endif()
