# gravcomp::identification against truth models it was not told.
gravcomp_add_test(test_identification SOURCES identification_test.cpp mutant_guard_test.cpp LIBS gravcomp::identification)
gravcomp_add_test(test_identification_allocation SOURCES add_hold_allocation_test.cpp
  LIBS gravcomp::identification gravcomp_allocation_counter)

# The tool, as processes.
if(TARGET gravcomp-identify)
  gravcomp_add_test(test_identify_tool SOURCES identify_tool_test.cpp LIBS gravcomp::identification gravcomp::urdf)
  target_include_directories(test_identify_tool PRIVATE ${PROJECT_SOURCE_DIR}/lib/testing)
  target_compile_definitions(test_identify_tool PRIVATE GRAVCOMP_IDENTIFY_EXE="$<TARGET_FILE:gravcomp-identify>")
  add_dependencies(test_identify_tool gravcomp-identify)
endif()
