# gravcomp::control in process: the control law, its safeguards and its clocks.
gravcomp_add_test(test_control SOURCES controller_test.cpp elastic_joints_test.cpp run_clock_test.cpp latest_value_test.cpp deprecated_names_test.cpp LIBS gravcomp::control)
gravcomp_add_test(test_control_allocation SOURCES tick_allocation_test.cpp LIBS gravcomp::control gravcomp_allocation_counter)
gravcomp_add_test(test_payload_estimator SOURCES payload_estimator_test.cpp LIBS gravcomp::control gravcomp::urdf gravcomp_allocation_counter)
