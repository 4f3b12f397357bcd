# PCLPSO master daemon (Algorithm 2): elite pool, gbest broadcast, stop criteria, results.
gaitswarm_library(master
  SOURCES master.cpp master_status.cpp history.cpp status_server.cpp status_page.cpp
  DEPS gaitswarm::problem gaitswarm::net gaitswarm::pso gaitswarm::common)
