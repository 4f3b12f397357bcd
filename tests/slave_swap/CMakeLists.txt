# The swap daemon against hostile agents, and the agent against a lying swap (in process, real
# daemons over loopback).
gaitswarm_test(gaitswarm_slave_swap_tests
  SOURCES swap_bad_input_test.cpp agent_lying_swap_test.cpp
  DEPS gaitswarm::master gaitswarm::slave_swap gaitswarm::agent_client)
