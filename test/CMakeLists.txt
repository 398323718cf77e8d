find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(STATUS "gravcomp: GoogleTest not found (libgtest-dev): no tests")
  return()
endif()
include(GoogleTest)

# Every test program's main: a temporary directory of its own per process (test_main.cpp).
add_library(gravcomp_test_main STATIC common/test_main.cpp)
target_link_libraries(gravcomp_test_main PUBLIC GTest::gtest)

# One precompiled header for every test program: GoogleTest, Eigen and the core's headers, which
# take most of a small test file's compile time, parsed once per build instead of once per file.
# A test program whose flags make the header unusable still builds (GCC then reads the text).
add_library(gravcomp_test_pch OBJECT common/precompiled.cpp)
target_link_libraries(gravcomp_test_pch PRIVATE GTest::gtest gravcomp::gravcomp)
# -fno-strict-aliasing: as the LCM types need it (lcmtypes/CMakeLists.txt); a precompiled header
# keeps the optimization flags it was built with, so every test program shares it.
target_compile_options(gravcomp_test_pch PRIVATE -Wall -Wextra -fno-strict-aliasing)
# Compiled as the test programs are (position-independent executables), or GCC refuses the header.
set_target_properties(gravcomp_test_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)
if(CMAKE_POSITION_INDEPENDENT_CODE)
  target_compile_options(gravcomp_test_pch PRIVATE -fPIE)
endif()
target_precompile_headers(gravcomp_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <gravcomp/gravcomp.hpp>)

# gravcomp_add_test(NAME SOURCES... LIBS ... [PROPERTIES ...]): one GoogleTest executable, each
# TEST a ctest test (with those ctest properties, e.g. RUN_SERIAL TRUE for a timing-sensitive one).
function(gravcomp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} gravcomp_test_main gravcomp_testing_support)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test/common)
  target_compile_definitions(${name} PRIVATE GRAVCOMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRAVCOMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -fno-strict-aliasing)
  target_precompile_headers(${name} REUSE_FROM gravcomp_test_pch)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-bin)
  if(ARG_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Each layer's tests, when the layer was built.
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(identification)
add_subdirectory(packaging)
if(TARGET gravcomp_urdf)
  add_subdirectory(urdf)
endif()
if(TARGET gravcomp_simbody)
  add_subdirectory(simbody)
endif()
if(TARGET gravcomp_lcmtypes)
  add_subdirectory(lcm)
  add_subdirectory(apps)
endif()
add_subdirectory(fuzz)

# The benchmark's checks, run as a test but timing nothing (no benchmark matches the filter):
# every implementation against Simbody and KDL, and the batch functions against the single calls
# on every pool configuration and every path this CPU has. Built only with the benchmarks.
if(TARGET compensation_bench)
  add_test(NAME bench_pools_agree COMMAND compensation_bench --benchmark_filter=^$)
  set_tests_properties(bench_pools_agree PROPERTIES PASS_REGULAR_EXPRESSION "regressorBatch agree with the single calls")
endif()
