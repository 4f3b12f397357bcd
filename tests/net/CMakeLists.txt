gaitswarm_test(gaitswarm_net_tests
  SOURCES frame_test.cpp auth_test.cpp message_test.cpp session_test.cpp reconnect_test.cpp
  DEPS gaitswarm::net)
gaitswarm_test(gaitswarm_net_fuzz_tests
  SOURCES fuzz_test.cpp
  DEPS gaitswarm::net
  LABELS fuzz)

# libFuzzer target of the wire codec (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DGAITSWARM_LIBFUZZER=ON
if(GAITSWARM_LIBFUZZER)
  add_executable(gaitswarm_fuzz_wire libfuzzer/fuzz_wire.cpp)
  target_link_libraries(gaitswarm_fuzz_wire PRIVATE gaitswarm::net gaitswarm::warnings)
  target_compile_options(gaitswarm_fuzz_wire PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(gaitswarm_fuzz_wire PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
