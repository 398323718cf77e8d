# Google Benchmark programs (built by default, never run as tests). Run them with
# `bash scripts/bench.sh`, which writes build/bench/results.md (see bench/README.md).
#
# Flags: the project's own (CMAKE_BUILD_TYPE=Release: -O3 -DNDEBUG), as libgravcomp is built; no
# -ffast-math, no -march=native. The Simbody harness keeps Simbody's headers out of this code
# (docs/design.md §4), so -DNDEBUG is safe here.

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "gravcomp: Google Benchmark not found (libbenchmark-dev): no benchmarks")
  return()
endif()
if(NOT TARGET gravcomp_simbody)
  return()  # the comparison needs the URDF loader and Simbody (said above when they are missing)
endif()

add_executable(compensation_bench compensation_bench.cpp)
target_link_libraries(compensation_bench PRIVATE gravcomp::gravcomp gravcomp::urdf gravcomp::simbody benchmark::benchmark)
target_include_directories(compensation_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(compensation_bench PRIVATE gravcomp_testing_support)
target_compile_definitions(compensation_bench PRIVATE
  GRAVCOMP_RAVEN_LEFT_URDF="${PROJECT_SOURCE_DIR}/urdf/raven_left.urdf"
  GRAVCOMP_BENCH_URDF_DIR="${CMAKE_CURRENT_BINARY_DIR}/urdf")
target_compile_options(compensation_bench PRIVATE -Wall -Wextra)
set_target_properties(compensation_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# --- Orocos KDL + kdl_parser (optional) -----------------------------------------------------------
include(${PROJECT_SOURCE_DIR}/cmake/GravcompKDL.cmake)
if(TARGET gravcomp_kdl)
  target_compile_definitions(compensation_bench PRIVATE GRAVCOMP_BENCH_HAVE_KDL)
  target_link_libraries(compensation_bench PRIVATE gravcomp_kdl)
endif()

# --- the controller tick and the LCM round trip ---------------------------------------------------
if(TARGET gravcomp_controller_lcm AND TARGET gravcomp-hub AND TARGET gravcomp-controller)
  add_executable(tick_bench tick_bench.cpp)
  target_link_libraries(tick_bench PRIVATE gravcomp_controller_lcm gravcomp::lcm_common benchmark::benchmark)
  target_link_libraries(tick_bench PRIVATE gravcomp_testing_support)
  target_compile_definitions(tick_bench PRIVATE
    GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>" GRAVCOMP_CONTROLLER_EXE="$<TARGET_FILE:gravcomp-controller>")
  target_compile_options(tick_bench PRIVATE -Wall -Wextra)
  set_target_properties(tick_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(tick_bench gravcomp-hub gravcomp-controller)
endif()

# --- real-time jitter: hub, controller and plant in real time, with and without --rt ------------
if(TARGET gravcomp-hub AND TARGET gravcomp-controller AND TARGET gravcomp-plant)
  add_executable(jitter_bench jitter_bench.cpp)
  target_link_libraries(jitter_bench PRIVATE benchmark::benchmark gravcomp_testing_support)
  target_compile_definitions(jitter_bench PRIVATE GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>"
    GRAVCOMP_CONTROLLER_EXE="$<TARGET_FILE:gravcomp-controller>" GRAVCOMP_PLANT_EXE="$<TARGET_FILE:gravcomp-plant>")
  target_compile_options(jitter_bench PRIVATE -Wall -Wextra)
  set_target_properties(jitter_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(jitter_bench gravcomp-hub gravcomp-controller gravcomp-plant)
endif()

# --- the hub under attack: a live client's round trips, their median and worst case --------------
if(TARGET gravcomp-hub)
  find_package(Threads REQUIRED)
  add_executable(hub_attack_bench hub_attack_bench.cpp)
  target_link_libraries(hub_attack_bench PRIVATE benchmark::benchmark gravcomp_testing_support Threads::Threads)
  target_include_directories(hub_attack_bench PRIVATE ${PROJECT_SOURCE_DIR}/test/lcm ${PROJECT_SOURCE_DIR}/apps/hub)
  target_compile_definitions(hub_attack_bench PRIVATE GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>")
  target_compile_options(hub_attack_bench PRIVATE -Wall -Wextra)
  set_target_properties(hub_attack_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(hub_attack_bench gravcomp-hub)
endif()
