# The swap daemon: straggler deadline (config, takeover message), and against hostile agents; the
# agent against a lying swap (in process, real daemons over loopback).
gaitswarm_test(gaitswarm_slave_swap_tests
  SOURCES straggler_test.cpp swap_bad_input_test.cpp agent_lying_swap_test.cpp
  DEPS gaitswarm::master gaitswarm::slave_swap gaitswarm::net gaitswarm::agent_client)
