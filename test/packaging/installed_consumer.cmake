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
foreach(path include/gravcomp/gravcomp.hpp include/gravcomp/urdf.hpp lib/cmake/gravcomp/gravcompConfig.cmake
             share/gravcomp/urdf/raven_left.urdf)
  if(NOT EXISTS ${prefix}/${path})
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

run(${WORK_DIR}/build/hold_raven)
if(NOT last_output MATCHES "raven-left home, 20 deg tilt: -?[0-9.]+ -?[0-9.]+ -?[0-9.]+")
  message(FATAL_ERROR "hold_raven printed:\n${last_output}")
endif()
# The 4-link chain straight out: joint 0 carries 4 kg with first moment 0.15+0.45+0.75+1.05 = 2.4 kg m.
if(NOT last_output MATCHES "straight out: (-?)23.5440 ")
  message(FATAL_ERROR "hold_raven's 4-link torques are off:\n${last_output}")
endif()

run(${WORK_DIR}/build/hold_urdf ${prefix}/share/gravcomp/urdf/raven_left.urdf)
if(NOT last_output MATCHES "shoulder -?[0-9.]+\nelbow -?[0-9.]+\ninsertion -?[0-9.]+")
  message(FATAL_ERROR "hold_urdf printed:\n${last_output}")
endif()
run(${WORK_DIR}/build/check_on_simbody ${prefix}/share/gravcomp/urdf/raven_left.urdf)
if(NOT last_output MATCHES "largest difference from Simbody: ")
  message(FATAL_ERROR "check_on_simbody printed:\n${last_output}")
endif()
message(STATUS "installed package works:\n${last_output}")
