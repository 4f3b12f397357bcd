# Particle agent (Algorithm 4), the fitness backend seam and the run config shared by the daemons.
gaitswarm_library(agent_client
  SOURCES train_config.cpp fitness_backend.cpp nao_backend.cpp run_files.cpp agent.cpp
  DEPS gaitswarm::net gaitswarm::pso gaitswarm::optim gaitswarm::fitness gaitswarm::walk_engine gaitswarm::common)
