# Particle agent (Algorithm 4), the fitness backend seam and the gait describer (agent side).
gaitswarm_library(agent_client
  SOURCES fitness_backend.cpp nao_backend.cpp agent.cpp
  DEPS gaitswarm::problem gaitswarm::net gaitswarm::pso gaitswarm::fitness gaitswarm::walk_engine gaitswarm::common)
