# The experiment library behind the CLI: layered plans, the process supervisor, progress, and
# compare, validate and run_train in process on cheap objectives (benchmark functions; the
# daemons and simulators they start are this build's gaitswarm).
gaitswarm_test(gaitswarm_experiment_tests
  SOURCES layered_plan_test.cpp supervisor_test.cpp train_progress_test.cpp compare_test.cpp validate_test.cpp
          train_test.cpp
  DEPS gaitswarm::experiment)
add_dependencies(gaitswarm_experiment_tests gaitswarm)
