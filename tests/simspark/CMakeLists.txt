gaitswarm_test(gaitswarm_simspark_tests
  SOURCES framing_test.cpp sexp_test.cpp perception_test.cpp command_test.cpp trainer_test.cpp
          connection_test.cpp wire_format_test.cpp
  DEPS gaitswarm::simspark nlohmann_json::nlohmann_json)
# wire_format_test.cpp checks an internal codec helper (src/simspark/detail).
target_include_directories(gaitswarm_simspark_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Bounded random-input test, a few seconds.
gaitswarm_test(gaitswarm_simspark_fuzz_tests
  SOURCES fuzz_test.cpp
  DEPS gaitswarm::simspark nlohmann_json::nlohmann_json
  LABELS fuzz
  TIMEOUT 120)

# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DGAITSWARM_LIBFUZZER=ON
option(GAITSWARM_LIBFUZZER "Build the libFuzzer targets of the SimSpark codec (clang only)" OFF)
if(GAITSWARM_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAITSWARM_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  foreach(target perception agent_message trainer_message framing)
    add_executable(gaitswarm_fuzz_${target} libfuzzer/fuzz_${target}.cpp)
    target_link_libraries(gaitswarm_fuzz_${target} PRIVATE gaitswarm::simspark gaitswarm::warnings)
    target_compile_options(gaitswarm_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(gaitswarm_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
