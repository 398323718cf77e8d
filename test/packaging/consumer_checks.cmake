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

# expect_prints(<program> [<argument>...] PRINTS <regex>...): runs it and fails unless what it
# prints matches every regex.
function(expect_prints)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "" "PRINTS")
  run(${arg_UNPARSED_ARGUMENTS})
  foreach(pattern ${arg_PRINTS})
    if(NOT last_output MATCHES "${pattern}")
      list(GET arg_UNPARSED_ARGUMENTS 0 program)
      message(FATAL_ERROR "${program} printed:\n${last_output}\n(expected to match: ${pattern})")
    endif()
  endforeach()
  set(last_output "${last_output}" PARENT_SCOPE)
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
  set(urdf_dir ${prefix}/share/gravcomp/urdf)

  # The 4-link chain straight out: joint 0 carries 4 kg with first moment 0.15+0.45+0.75+1.05 = 2.4 kg m.
  expect_prints(${build_dir}/hold_raven PRINTS
    "raven-left home, 20 deg tilt: -?[0-9.]+ -?[0-9.]+ -?[0-9.]+" "straight out: (-?)23.5440 ")
  if(WITH_IDENTIFICATION)  # calibration from the installed package: the unseen hold predicted exactly
    expect_prints(${build_dir}/calibrate_online PRINTS
      "60 holds \\([0-9]+ tilted\\), rank [0-9]+ of 12\nunseen hold: error [-0-9.e+]+ N m identified")
  endif()
  if(WITH_URDF)
    expect_prints(${build_dir}/hold_urdf ${urdf_dir}/raven_left.urdf PRINTS
      "shoulder -?[0-9.]+\nelbow -?[0-9.]+\ninsertion -?[0-9.]+")
    # The whole control law, from the installed package: every state answered, the garbage reading
    # counted, the command exact against the tilt, and bounded by the URDF's effort limits.
    expect_prints(${build_dir}/control_loop ${urdf_dir}/six_axis_arm.urdf PRINTS
      "6 joints, 2000 of 2000 states answered, rejected readings 1\n" "holding torque: [-0-9.e+]+ N m \\(exact\\)"
      "torque limits from the URDF: 150 150 150 28 28 28")
  endif()
  if(WITH_SIMBODY)
    expect_prints(${build_dir}/check_on_simbody ${urdf_dir}/raven_left.urdf PRINTS "largest difference from Simbody: ")
  endif()
  set(last_output "${last_output}" PARENT_SCOPE)
endfunction()
