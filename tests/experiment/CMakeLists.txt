# The experiment library behind the CLI: layered plans, the process supervisor, progress.
gaitswarm_test(gaitswarm_experiment_tests
  SOURCES layered_plan_test.cpp supervisor_test.cpp train_progress_test.cpp
  DEPS gaitswarm::experiment)
