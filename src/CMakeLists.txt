# One library target per area; dependencies point one way (docs/architecture.md).
add_subdirectory(common)
add_subdirectory(nao)
foreach(area simspark sim walk_engine fitness pso optim problem net master slave_swap agent_client report experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
add_subdirectory(cli)
