# The master daemon in process against hostile peers (real Master, swaps and agents over loopback).
gaitswarm_test(gaitswarm_master_tests
  SOURCES master_bad_input_test.cpp
  DEPS gaitswarm::master gaitswarm::slave_swap gaitswarm::agent_client)
