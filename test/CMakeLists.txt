find_package(GTest REQUIRED)
include(GoogleTest)

# gravcomp_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, each TEST a ctest test.
function(gravcomp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test/common)
  target_compile_definitions(${name} PRIVATE GRAVCOMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRAVCOMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-bin)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(urdf)
add_subdirectory(packaging)
add_subdirectory(simbody)
add_subdirectory(lcm)
add_subdirectory(apps)
