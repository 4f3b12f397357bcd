# The swap daemon: straggler deadline (config, takeover message), against hostile agents, across a
# stop and resume and with an agent whose first evaluation fails; the
# agent against a lying swap (in process, real daemons over loopback).
gaitswarm_test(gaitswarm_slave_swap_tests
  SOURCES straggler_test.cpp swap_bad_input_test.cpp agent_lying_swap_test.cpp swap_resume_test.cpp
  DEPS gaitswarm::master gaitswarm::slave_swap gaitswarm::net gaitswarm::agent_client)
