# Helpers the tests and the benchmarks share (never installed): a seeded random URDF generator and
# a child-process runner for the apps.
add_library(gravcomp_testing_support INTERFACE)
target_include_directories(gravcomp_testing_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
