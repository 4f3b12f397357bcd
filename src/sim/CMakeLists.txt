# Embedded simulator. Physics (World, NAO body) and server parts share one library target.
gaitswarm_library(sim
  SOURCES
    world.cpp
    world_fast.cpp world_fast_lcp.cpp world_fast_tree.cpp
    nao_body.cpp
    contact.cpp
    # server side: game state, vision, referee, monitor, simulation
    game_state.cpp vision.cpp referee.cpp monitor.cpp
    simulation.cpp simulation_commands.cpp simulation_sense.cpp server.cpp
  DEPS gaitswarm::common gaitswarm::nao gaitswarm::simspark Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::ODE)
