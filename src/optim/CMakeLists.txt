# The run config schema (configs/bench/*.json; run_config.hpp, params.hpp): plain values and
# their one loader, without the optimisers, so the daemons read run configs without linking them.
gaitswarm_library(optim_config
  SOURCES run_config.cpp params.cpp
  DEPS gaitswarm::pso gaitswarm::common)
# Baseline optimisers behind the Optimizer/Evaluator seam (docs/pso.md), made from a run config.
gaitswarm_library(optim
  SOURCES optimizer.cpp canonical_pso.cpp cmaes.cpp binary_ga.cpp cfo.cpp clpso_optimizer.cpp
          make_optimizer.cpp pagmo_pso.cpp
  DEPS gaitswarm::optim_config gaitswarm::pso gaitswarm::common Eigen3::Eigen
  PRIVATE_DEPS Pagmo::pagmo)
