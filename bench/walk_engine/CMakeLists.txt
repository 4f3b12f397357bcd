# Walk harness (engine against the embedded simulator's World), physics transfer (one physics
# against another on walks; both share walk_trial's trial loop) and engine micro-benchmarks.
if(TARGET gaitswarm::sim AND TARGET gaitswarm::walk_engine)
  add_library(gaitswarm_bench_walk_trial STATIC walk_trial.cpp)
  target_link_libraries(gaitswarm_bench_walk_trial PUBLIC gaitswarm::sim gaitswarm::walk_engine
                        PRIVATE gaitswarm::warnings)
  add_executable(gaitswarm_walk_harness walk_harness.cpp)
  target_link_libraries(gaitswarm_walk_harness PRIVATE gaitswarm_bench_walk_trial CLI11::CLI11
                        gaitswarm::warnings)
  add_executable(gaitswarm_physics_transfer physics_transfer.cpp)
  target_link_libraries(gaitswarm_physics_transfer PRIVATE gaitswarm_bench_walk_trial CLI11::CLI11
                        gaitswarm::warnings)
endif()
if(TARGET gaitswarm::walk_engine)
  add_executable(gaitswarm_walk_engine_bench engine_cycle_bench.cpp)
  target_link_libraries(gaitswarm_walk_engine_bench PRIVATE gaitswarm::walk_engine benchmark::benchmark
                        gaitswarm::warnings)
endif()
