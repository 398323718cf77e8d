# The core library's tests: Eigen only, no URDF. Each file has one subject; the shared helpers
# (random chains, the independent reference model, torque comparison) live in test/common.
gravcomp_add_test(gravcomp_core_test
  SOURCES
    axis_to_z_test.cpp
    chain_conversion_test.cpp
    closed_form_test.cpp
    compensation_properties_test.cpp
    dh_test.cpp
    envelope_test.cpp
    exact_compensation_test.cpp
    fast_single_call_test.cpp
    fast_trig_test.cpp
    batch_test.cpp
    kinematics_test.cpp
    model_errors_test.cpp
    mutant_guard_test.cpp
    payload_test.cpp
    potential_energy_test.cpp
    raven_arm_test.cpp
    raven_transmission_test.cpp
    regressor_batch_test.cpp
    regressor_test.cpp
    thesis_reference_test.cpp
    sensor_test.cpp
    text_test.cpp
    tick_errors_test.cpp
    transmission_test.cpp
  LIBS gravcomp::gravcomp)

# Its own executable: it replaces the global allocation functions.
gravcomp_add_test(gravcomp_no_allocation_test SOURCES no_allocation_test.cpp LIBS gravcomp::gravcomp gravcomp_allocation_counter)
