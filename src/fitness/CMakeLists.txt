# Fitness: F1/F2 terms (Tao et al. 2021 Eqs. 23-28), fall/shake/ZMP measures, episodes, protocols.
# The episode runner needs the walk engine; without it only the pure terms are built.
set(_fitness_sources support_polygon.cpp fall.cpp terms.cpp config.cpp)
set(_fitness_deps gaitswarm::simspark gaitswarm::nao gaitswarm::common Eigen3::Eigen)
if(TARGET gaitswarm::walk_engine)
  list(APPEND _fitness_sources steering.cpp episode_detail.cpp episode.cpp backend.cpp protocol.cpp gait_files.cpp)
  list(APPEND _fitness_deps gaitswarm::walk_engine)
endif()
gaitswarm_library(fitness SOURCES ${_fitness_sources} DEPS ${_fitness_deps})
