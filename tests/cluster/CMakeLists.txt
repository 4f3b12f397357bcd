# Cluster topologies with real `gaitswarm` processes: the roles started by hand across hosts
# (network namespaces stand in for the hosts; needs root, skipped otherwise), and the
# `gaitswarm history` merge that such runs end with.
add_test(NAME cluster.netns_multi_host_training
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_run.sh $<TARGET_FILE:gaitswarm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.netns_multi_host_training PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 240)

gaitswarm_test(gaitswarm_cluster_tests
  SOURCES history_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 120)
add_dependencies(gaitswarm_cluster_tests gaitswarm)
