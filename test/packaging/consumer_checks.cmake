# Included by the packaging scripts (cmake -P): run a command, and build examples/consumer against
# an installed gravcomp and check what each of its programs prints.

# run(<command>...): fails the script with the command's output unless it exits 0; the standard
# output is left in last_output.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# check_consumer(<prefix> <build dir>): configures and builds examples/consumer against the
# gravcomp installed in <prefix> and runs each program built. Uses SOURCE_DIR, GENERATOR,
# CONSUMER_FLAGS (a sanitized libgravcomp needs its consumers built with the same sanitizers),
# WITH_IDENTIFICATION, WITH_URDF and WITH_SIMBODY (whether those components are installed) and
# CONSUMER_OPTIONS (more configure arguments; default: a Release build).
function(check_consumer prefix build_dir)
  if(NOT DEFINED CONSUMER_OPTIONS)
    set(CONSUMER_OPTIONS -DCMAKE_BUILD_TYPE=Release)
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${build_dir} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} ${CONSUMER_OPTIONS} "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}")
  run(${CMAKE_COMMAND} --build ${build_dir})

  run(${build_dir}/hold_raven)
  if(NOT last_output MATCHES "raven-left home, 20 deg tilt: -?[0-9.]+ -?[0-9.]+ -?[0-9.]+")
    message(FATAL_ERROR "hold_raven printed:\n${last_output}")
  endif()
  # The 4-link chain straight out: joint 0 carries 4 kg with first moment 0.15+0.45+0.75+1.05 = 2.4 kg m.
  if(NOT last_output MATCHES "straight out: (-?)23.5440 ")
    message(FATAL_ERROR "hold_raven's 4-link torques are off:\n${last_output}")
  endif()

  # Calibration from the installed package: the unseen hold predicted exactly.
  if(WITH_IDENTIFICATION)
    run(${build_dir}/calibrate_online)
    if(NOT last_output MATCHES "60 holds \\([0-9]+ tilted\\), rank [0-9]+ of 12\nunseen hold: error [-0-9.e+]+ N m identified")
      message(FATAL_ERROR "calibrate_online printed:\n${last_output}")
    endif()
  endif()

  if(WITH_URDF)
    run(${build_dir}/hold_urdf ${prefix}/share/gravcomp/urdf/raven_left.urdf)
    if(NOT last_output MATCHES "shoulder -?[0-9.]+\nelbow -?[0-9.]+\ninsertion -?[0-9.]+")
      message(FATAL_ERROR "hold_urdf printed:\n${last_output}")
    endif()
    # The whole control law, from the installed package: every state answered, the garbage reading
    # counted, the command exact against the tilt, and bounded by the URDF's effort limits.
    run(${build_dir}/control_loop ${prefix}/share/gravcomp/urdf/six_axis_arm.urdf)
    if(NOT last_output MATCHES "6 joints, 2000 of 2000 states answered, rejected readings 1\n"
       OR NOT last_output MATCHES "holding torque: [-0-9.e+]+ N m \\(exact\\)"
       OR NOT last_output MATCHES "torque limits from the URDF: 150 150 150 28 28 28")
      message(FATAL_ERROR "control_loop printed:\n${last_output}")
    endif()
  endif()
  if(WITH_SIMBODY)
    run(${build_dir}/check_on_simbody ${prefix}/share/gravcomp/urdf/raven_left.urdf)
    if(NOT last_output MATCHES "largest difference from Simbody: ")
      message(FATAL_ERROR "check_on_simbody printed:\n${last_output}")
    endif()
  endif()
  set(last_output "${last_output}" PARENT_SCOPE)
endfunction()
