gaitswarm_test(gaitswarm_problem_tests
  SOURCES train_config_test.cpp problem_test.cpp
  DEPS gaitswarm::problem)
