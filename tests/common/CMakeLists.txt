gaitswarm_test(gaitswarm_common_tests
  SOURCES config_test.cpp rng_test.cpp
  DEPS gaitswarm::common)

# Bounded random-input test of the config loaders, a few seconds.
gaitswarm_test(gaitswarm_config_fuzz_tests
  SOURCES config_fuzz_test.cpp
  DEPS gaitswarm::experiment gaitswarm::agent_client gaitswarm::fitness gaitswarm::walk_engine
  LABELS fuzz
  TIMEOUT 120)

# libFuzzer target (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DGAITSWARM_LIBFUZZER=ON
if(GAITSWARM_LIBFUZZER)
  add_executable(gaitswarm_fuzz_config libfuzzer/fuzz_config.cpp)
  target_include_directories(gaitswarm_fuzz_config PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(gaitswarm_fuzz_config PRIVATE GAITSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(gaitswarm_fuzz_config PRIVATE gaitswarm::experiment gaitswarm::agent_client gaitswarm::fitness
                        gaitswarm::walk_engine gaitswarm::warnings)
  target_compile_options(gaitswarm_fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(gaitswarm_fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
