# One GoogleTest executable per area; integration tests (real processes) carry the label
# "integration", fuzz/bounded random-input tests the label "fuzz", the tests against a real
# rcssserver3d the label "rcssserver3d" (opt-in through GAITSWARM_RCSSSERVER3D, else skipped).
add_subdirectory(common)
foreach(area nao simspark sim walk_engine fitness pso optim problem net master slave_swap agent_client report experiment cli integration cluster
             rcssserver3d)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
