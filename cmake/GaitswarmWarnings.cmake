# Warnings (and sanitizers) live on one INTERFACE target that every gaitswarm target links.
add_library(gaitswarm_warnings INTERFACE)
add_library(gaitswarm::warnings ALIAS gaitswarm_warnings)
target_compile_options(gaitswarm_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough)
if(GAITSWARM_WERROR)
  target_compile_options(gaitswarm_warnings INTERFACE -Werror)
endif()
if(GAITSWARM_SANITIZE)
  target_compile_options(gaitswarm_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(gaitswarm_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Precompiled headers: the third-party headers nearly every file includes (nlohmann/json, spdlog
# with fmt, Eigen; GoogleTest in tests) are compiled twice, not once per file: by gaitswarm_common
# for every library and the executable, and by gaitswarm_test_pch for every test. The users of one
# header share every flag that matters (build type, warnings, sanitizers, C++20, the fmt/spdlog
# definitions through gaitswarm::common, which every target links, gtest's in tests); GCC checks
# that (-Winvalid-pch, an error with GAITSWARM_WERROR). Measured: about 1-2.5 s
# less per file that includes json, spdlog or gtest (docs/benchmarks.md "Build").
option(GAITSWARM_PCH "Precompile the common third-party headers" ON)
set(GAITSWARM_PCH_HEADERS <algorithm> <cmath> <functional> <map> <memory> <optional> <string>
    <string_view> <vector> <Eigen/Core> <nlohmann/json.hpp> <spdlog/spdlog.h>)
function(gaitswarm_pch target)
  if(NOT GAITSWARM_PCH)
    return()
  endif()
  if(target STREQUAL "gaitswarm_common")
    target_precompile_headers(${target} PRIVATE ${GAITSWARM_PCH_HEADERS})
  else()
    target_precompile_headers(${target} REUSE_FROM gaitswarm_common)
  endif()
endfunction()
function(gaitswarm_test_pch target)
  if(NOT GAITSWARM_PCH)
    return()
  endif()
  if(NOT TARGET gaitswarm_test_pch)
    add_library(gaitswarm_test_pch OBJECT ${PROJECT_SOURCE_DIR}/tests/support/pch.cpp)
    target_link_libraries(gaitswarm_test_pch PRIVATE gaitswarm::common gaitswarm::warnings GTest::gtest)
    target_precompile_headers(gaitswarm_test_pch PRIVATE ${GAITSWARM_PCH_HEADERS} <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} REUSE_FROM gaitswarm_test_pch)
endfunction()

# gaitswarm_library(NAME area SOURCES ... DEPS ...) -> target gaitswarm_<area>, alias gaitswarm::<area>
function(gaitswarm_library area)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(gaitswarm_${area} STATIC ${ARG_SOURCES})
  add_library(gaitswarm::${area} ALIAS gaitswarm_${area})
  target_include_directories(gaitswarm_${area} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                               PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(gaitswarm_${area} PUBLIC ${ARG_DEPS} PRIVATE gaitswarm::warnings ${ARG_PRIVATE_DEPS})
  target_compile_features(gaitswarm_${area} PUBLIC cxx_std_20)
  gaitswarm_pch(gaitswarm_${area})
endfunction()

# gaitswarm_test(NAME SOURCES ... DEPS ... [LABELS ...]) -> GoogleTest executable discovered by CTest
function(gaitswarm_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} gaitswarm::common gaitswarm::warnings GTest::gtest GTest::gtest_main)
  gaitswarm_test_pch(${name})
  target_compile_definitions(${name} PRIVATE
    GAITSWARM_FIXTURES_DIR="${GAITSWARM_FIXTURES_DIR}"
    GAITSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GAITSWARM_BINARY="$<TARGET_FILE:gaitswarm>")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set(_labels unit)
  if(ARG_LABELS)
    set(_labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${_labels}" TIMEOUT ${ARG_TIMEOUT})
endfunction()
