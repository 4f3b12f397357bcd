# Swap daemon of one group (Algorithm 3): local pool, lbest/gbest exchange, checkpoints.
gaitswarm_library(slave_swap
  SOURCES swap.cpp
  DEPS gaitswarm::problem gaitswarm::net gaitswarm::pso gaitswarm::common)
