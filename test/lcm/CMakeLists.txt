# LCM: generated types, gravcomp-hub (as a process), openLcm(), lcm-logger + gravcomp-log.
if(NOT TARGET gravcomp-hub OR NOT TARGET gravcomp-log OR NOT TARGET gravcomp_lcm_common)
  message(STATUS "test/lcm: the LCM apps are not built (GRAVCOMP_BUILD_APPS=OFF): skipping their tests")
  return()
endif()

gravcomp_add_test(test_lcm_types SOURCES types_test.cpp LIBS gravcomp::lcmtypes)

set(_lcm_tool_definitions
  GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>"
  GRAVCOMP_LOG_EXE="$<TARGET_FILE:gravcomp-log>"
  LCM_LOGGER_EXE="$<$<BOOL:${LCM_LOGGER_EXECUTABLE}>:${LCM_LOGGER_EXECUTABLE}>")
foreach(_t test_lcm_hub test_lcm_log)
  string(REPLACE "test_lcm_" "" _src ${_t})
  gravcomp_add_test(${_t} SOURCES ${_src}_test.cpp LIBS gravcomp::lcm_common gravcomp::lcmtypes)
  target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR}/apps/hub)
  target_compile_definitions(${_t} PRIVATE ${_lcm_tool_definitions})
  add_dependencies(${_t} gravcomp-hub gravcomp-log)
endforeach()
# The library gravcomp-log runs (gravcomp::logs), against the command's output.
target_link_libraries(test_lcm_log PRIVATE gravcomp::logs)

# Logs of the older types (lcmtypes/legacy), through gravcomp-log.
gravcomp_add_test(test_lcm_older_logs SOURCES older_logs_test.cpp LIBS gravcomp::lcm_common gravcomp::lcmtypes)
target_include_directories(test_lcm_older_logs PRIVATE ${GRAVCOMP_LCM_LEGACY_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/apps/hub)
target_compile_definitions(test_lcm_older_logs PRIVATE ${_lcm_tool_definitions})
add_dependencies(test_lcm_older_logs gravcomp-log gravcomp-hub gravcomp_lcmtypes_legacy_cpp)

# The hub's pattern matcher and request parser, in process.
gravcomp_add_test(test_hub_core SOURCES channel_pattern_test.cpp LIBS gravcomp_hub_core)

# The hub under attack, as a process. It compares a live client's round trips during each attack
# with its own before it, and runs alone so that other tests do not change one and not the other.
gravcomp_add_test(test_hub_stress SOURCES hub_stress_test.cpp LIBS PROPERTIES RUN_SERIAL TRUE)
target_include_directories(test_hub_stress PRIVATE ${PROJECT_SOURCE_DIR}/apps/hub)
target_compile_definitions(test_hub_stress PRIVATE GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>")
target_link_libraries(test_hub_stress PRIVATE gravcomp::lcm_common Threads::Threads)
add_dependencies(test_hub_stress gravcomp-hub)
