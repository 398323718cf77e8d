# Helpers the tests and the benchmarks share (never installed): a seeded random URDF generator and
# a child-process runner for the apps.
add_library(gravcomp_testing_support INTERFACE)
target_include_directories(gravcomp_testing_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# Counting replacements for the global allocators: link it into a test that proves a path
# allocation-free (allocation_counter.hpp).
add_library(gravcomp_allocation_counter STATIC allocation_counter.cpp)
target_include_directories(gravcomp_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gravcomp_allocation_counter PRIVATE -Wall -Wextra -Wno-mismatched-new-delete)
