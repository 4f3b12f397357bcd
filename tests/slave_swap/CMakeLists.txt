gaitswarm_test(gaitswarm_slave_swap_tests
  SOURCES straggler_test.cpp
  DEPS gaitswarm::slave_swap gaitswarm::net gaitswarm::agent_client)
