# cmake -P script: install, build the consumer against the install, run it, check its output.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# A component's headers and targets are installed with it, and only then.
set(paths_core include/gravcomp/gravcomp.hpp lib/cmake/gravcomp/gravcompConfig.cmake lib/cmake/gravcomp/gravcompTargets.cmake
         include/gravcomp/control.hpp lib/cmake/gravcomp/gravcompControlTargets.cmake
         include/gravcomp/identification.hpp lib/cmake/gravcomp/gravcompIdentificationTargets.cmake
         share/gravcomp/urdf/raven_left.urdf share/gravcomp/urdf/six_axis_arm.urdf)
set(paths_urdf include/gravcomp/urdf.hpp lib/cmake/gravcomp/gravcompUrdfTargets.cmake)
set(paths_simbody include/gravcomp/simbody/harness.hpp lib/cmake/gravcomp/gravcompSimbodyTargets.cmake)
foreach(component core urdf simbody)
  set(expected TRUE)
  if(component STREQUAL "urdf")
    set(expected ${WITH_URDF})
  elseif(component STREQUAL "simbody")
    set(expected ${WITH_SIMBODY})
  endif()
  foreach(path ${paths_${component}})
    if(expected AND NOT EXISTS ${prefix}/${path})
      message(FATAL_ERROR "not installed: ${path}")
    elseif(NOT expected AND EXISTS ${prefix}/${path})
      message(FATAL_ERROR "installed without its component (${component}): ${path}")
    endif()
  endforeach()
endforeach()

# A sanitized libgravcomp needs its consumers built with the same sanitizers.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

run(${WORK_DIR}/build/hold_raven)
if(NOT last_output MATCHES "raven-left home, 20 deg tilt: -?[0-9.]+ -?[0-9.]+ -?[0-9.]+")
  message(FATAL_ERROR "hold_raven printed:\n${last_output}")
endif()
# The 4-link chain straight out: joint 0 carries 4 kg with first moment 0.15+0.45+0.75+1.05 = 2.4 kg m.
if(NOT last_output MATCHES "straight out: (-?)23.5440 ")
  message(FATAL_ERROR "hold_raven's 4-link torques are off:\n${last_output}")
endif()

# Calibration from the installed package: the unseen hold predicted exactly.
run(${WORK_DIR}/build/calibrate_online)
if(NOT last_output MATCHES "60 holds \\([0-9]+ tilted\\), rank [0-9]+ of 12\nunseen hold: error [-0-9.e+]+ N m identified")
  message(FATAL_ERROR "calibrate_online printed:\n${last_output}")
endif()

if(WITH_URDF)
  run(${WORK_DIR}/build/hold_urdf ${prefix}/share/gravcomp/urdf/raven_left.urdf)
  if(NOT last_output MATCHES "shoulder -?[0-9.]+\nelbow -?[0-9.]+\ninsertion -?[0-9.]+")
    message(FATAL_ERROR "hold_urdf printed:\n${last_output}")
  endif()
endif()
if(WITH_URDF)
  # The whole control law, from the installed package: every state answered, the garbage reading
  # counted, the command exact against the tilt, and bounded by the URDF's effort limits.
  run(${WORK_DIR}/build/control_loop ${prefix}/share/gravcomp/urdf/six_axis_arm.urdf)
  if(NOT last_output MATCHES "6 joints, 2000 of 2000 states answered, rejected readings 1\n"
     OR NOT last_output MATCHES "holding torque: [-0-9.e+]+ N m \\(exact\\)"
     OR NOT last_output MATCHES "torque limits from the URDF: 150 150 150 28 28 28")
    message(FATAL_ERROR "control_loop printed:\n${last_output}")
  endif()
endif()
if(WITH_SIMBODY)
  run(${WORK_DIR}/build/check_on_simbody ${prefix}/share/gravcomp/urdf/raven_left.urdf)
  if(NOT last_output MATCHES "largest difference from Simbody: ")
    message(FATAL_ERROR "check_on_simbody printed:\n${last_output}")
  endif()
  # Asked for by name, the components must resolve their dependencies through the config.
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build-components -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DGRAVCOMP_COMPONENTS=urdf\;simbody "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}")
endif()
message(STATUS "installed package works:\n${last_output}")
