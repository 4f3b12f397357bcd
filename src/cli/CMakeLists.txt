add_executable(gaitswarm
  main.cpp
  probe_cmd.cpp sim_cmd.cpp walk_cmd.cpp eval_cmd.cpp train_cmd.cpp
  master_cmd.cpp swap_cmd.cpp agent_cmd.cpp compare_cmd.cpp report_cmd.cpp history_cmd.cpp)
target_include_directories(gaitswarm PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gaitswarm PRIVATE gaitswarm::warnings CLI11::CLI11 gaitswarm::common gaitswarm::nao)
# Every area library that exists is linked into the one executable.
foreach(area simspark sim walk_engine fitness pso optim problem net master slave_swap agent_client report experiment)
  if(TARGET gaitswarm::${area})
    target_link_libraries(gaitswarm PRIVATE gaitswarm::${area})
  endif()
endforeach()
set_target_properties(gaitswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gaitswarm_pch(gaitswarm)
