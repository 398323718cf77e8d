gravcomp_add_test(simbody_signal_test SOURCES signal_test.cpp base_motion_test.cpp LIBS gravcomp::simbody)
gravcomp_add_test(simbody_plant_test SOURCES plant_test.cpp elastic_plant_test.cpp link_accelerometer_test.cpp attachment_test.cpp
  payload_closed_loop_test.cpp
  LIBS gravcomp::simbody gravcomp::urdf)
gravcomp_add_test(simbody_harness_test
  SOURCES harness_sensor_test.cpp harness_vs_library_test.cpp harness_errors_test.cpp chosen_base_test.cpp
          harness_own_reading_test.cpp
  LIBS gravcomp::simbody gravcomp::urdf)
if(TARGET gravcomp-validate AND TARGET gravcomp-eval)
  gravcomp_add_test(simbody_validate_cli_test SOURCES validate_cli_test.cpp LIBS gravcomp::gravcomp gravcomp::simbody)
  add_dependencies(simbody_validate_cli_test gravcomp-eval)
  add_dependencies(simbody_validate_cli_test gravcomp-validate)
endif()
if(TARGET gravcomp-experiment)
  gravcomp_add_test(simbody_experiment_test SOURCES experiment_test.cpp LIBS gravcomp::urdf)
  add_dependencies(simbody_experiment_test gravcomp-experiment)
endif()
