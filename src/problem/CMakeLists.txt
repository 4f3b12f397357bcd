# The training problem as the daemons see it: the run config (optim's run config schema, library
# optim_config, + the "distributed" and "simulator" sections) and the description of its objective (box, names,
# start point). Nothing here evaluates a point, so the daemons need no fitness area.
gaitswarm_library(problem
  SOURCES train_config.cpp problem.cpp
  DEPS gaitswarm::optim_config gaitswarm::pso gaitswarm::common nlohmann_json::nlohmann_json)
