# The plant and controller apps: the controller's LCM path in process, then the real processes over LCM.
if(NOT TARGET gravcomp-controller OR NOT TARGET gravcomp-plant)
  return()
endif()
gravcomp_add_test(test_tick_allocation SOURCES tick_allocation_test.cpp LIBS gravcomp_controller_lcm gravcomp_allocation_counter)
gravcomp_add_test(test_apps_e2e SOURCES apps_e2e_test.cpp elastic_plant_e2e_test.cpp link_accelerometer_e2e_test.cpp payload_e2e_test.cpp LIBS gravcomp::lcmtypes gravcomp::lcm_common Eigen3::Eigen)
target_include_directories(test_apps_e2e PRIVATE ${PROJECT_SOURCE_DIR}/test/lcm)
target_compile_definitions(test_apps_e2e PRIVATE
  GRAVCOMP_HUB_EXE="$<TARGET_FILE:gravcomp-hub>"
  GRAVCOMP_PLANT_EXE="$<TARGET_FILE:gravcomp-plant>"
  GRAVCOMP_CONTROLLER_EXE="$<TARGET_FILE:gravcomp-controller>"
  GRAVCOMP_LOG_EXE="$<TARGET_FILE:gravcomp-log>"
  LCM_LOGGER_EXE="$<$<BOOL:${LCM_LOGGER_EXECUTABLE}>:${LCM_LOGGER_EXECUTABLE}>")
add_dependencies(test_apps_e2e gravcomp-hub gravcomp-plant gravcomp-controller gravcomp-log)

gravcomp_add_test(test_command_line SOURCES command_line_test.cpp LIBS gravcomp_cli)

# Every tool that reads a URDF, as processes.
gravcomp_add_test(test_urdf_tools SOURCES urdf_tools_test.cpp LIBS)
target_compile_definitions(test_urdf_tools PRIVATE
  GRAVCOMP_EVAL_EXE="$<TARGET_FILE:gravcomp-eval>"
  GRAVCOMP_VALIDATE_EXE="$<TARGET_FILE:gravcomp-validate>"
  GRAVCOMP_PLANT_EXE="$<TARGET_FILE:gravcomp-plant>"
  GRAVCOMP_CONTROLLER_EXE="$<TARGET_FILE:gravcomp-controller>")
add_dependencies(test_urdf_tools gravcomp-eval gravcomp-validate gravcomp-plant gravcomp-controller)

# Every tool given /dev/zero or a named pipe in each option that reads a text file, as processes.
gravcomp_add_test(test_untrusted_files SOURCES untrusted_files_test.cpp LIBS)
target_compile_definitions(test_untrusted_files PRIVATE
  GRAVCOMP_IDENTIFY_EXE="$<TARGET_FILE:gravcomp-identify>"
  GRAVCOMP_CONTROLLER_EXE="$<TARGET_FILE:gravcomp-controller>"
  GRAVCOMP_PLANT_EXE="$<TARGET_FILE:gravcomp-plant>"
  GRAVCOMP_VALIDATE_EXE="$<TARGET_FILE:gravcomp-validate>"
  GRAVCOMP_EXPERIMENT_EXE="$<TARGET_FILE:gravcomp-experiment>"
  GRAVCOMP_EVAL_EXE="$<TARGET_FILE:gravcomp-eval>"
  GRAVCOMP_ENVELOPE_EXE="$<TARGET_FILE:gravcomp-envelope>")
add_dependencies(test_untrusted_files gravcomp-identify gravcomp-controller gravcomp-plant gravcomp-validate gravcomp-experiment
  gravcomp-eval gravcomp-envelope)

# The JSON of gravcomp-experiment and gravcomp-identify for names that are UTF-8 and bytes that are not.
gravcomp_add_test(test_json_outputs SOURCES json_outputs_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
target_compile_definitions(test_json_outputs PRIVATE
  GRAVCOMP_IDENTIFY_EXE="$<TARGET_FILE:gravcomp-identify>"
  GRAVCOMP_EXPERIMENT_EXE="$<TARGET_FILE:gravcomp-experiment>")
add_dependencies(test_json_outputs gravcomp-identify gravcomp-experiment)
