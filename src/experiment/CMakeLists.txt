# The experiments behind the CLI's commands (docs/architecture.md): launching and supervising
# processes (own simulators, the training topology), train and layered plans, compare and
# validate on one protocol runner, the client commands (eval, walk, probe) and history. The CLI
# only parses options and calls in here.
gaitswarm_library(experiment
  SOURCES own_simulator.cpp server_ready.cpp supervisor.cpp train_progress.cpp train.cpp layered.cpp
          compare_config.cpp parallel_evaluator.cpp protocol_jobs.cpp validate.cpp compare.cpp
          walk_telemetry.cpp eval.cpp walk.cpp probe.cpp history.cpp
  DEPS gaitswarm::agent_client gaitswarm::master gaitswarm::fitness gaitswarm::report gaitswarm::problem gaitswarm::optim
       gaitswarm::net
       gaitswarm::simspark gaitswarm::walk_engine gaitswarm::common)
