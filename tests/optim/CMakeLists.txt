gaitswarm_test(gaitswarm_optim_tests
  SOURCES optimizers_test.cpp cmaes_test.cpp run_config_test.cpp
  DEPS gaitswarm::optim)
