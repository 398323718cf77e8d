# cmake -P script: install, build the consumer against the install, run it, check its output.
include(${CMAKE_CURRENT_LIST_DIR}/consumer_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# A component's headers and targets are installed with it, and only then.
set(paths_core include/gravcomp/gravcomp.hpp lib/cmake/gravcomp/gravcompConfig.cmake lib/cmake/gravcomp/gravcompTargets.cmake
         include/gravcomp/control.hpp lib/cmake/gravcomp/gravcompControlTargets.cmake
         include/gravcomp/identification.hpp lib/cmake/gravcomp/gravcompIdentificationTargets.cmake
         share/gravcomp/urdf/raven_left.urdf share/gravcomp/urdf/six_axis_arm.urdf)
set(paths_urdf include/gravcomp/urdf.hpp lib/cmake/gravcomp/gravcompUrdfTargets.cmake)
set(paths_simbody include/gravcomp/simbody/harness.hpp lib/cmake/gravcomp/gravcompSimbodyTargets.cmake)
set(paths_logs include/gravcomp/logs/log_columns.hpp include/gravcomp_lcm/channels.hpp include/gravcomp_lcm/lcmt_joint_state.hpp
         lib/cmake/gravcomp/gravcompLogsTargets.cmake)
foreach(component core urdf simbody logs)
  set(expected TRUE)
  if(component STREQUAL "urdf")
    set(expected ${WITH_URDF})
  elseif(component STREQUAL "simbody")
    set(expected ${WITH_SIMBODY})
  elseif(component STREQUAL "logs")
    set(expected ${WITH_LOGS})
  endif()
  foreach(path ${paths_${component}})
    if(expected AND NOT EXISTS ${prefix}/${path})
      message(FATAL_ERROR "not installed: ${path}")
    elseif(NOT expected AND EXISTS ${prefix}/${path})
      message(FATAL_ERROR "installed without its component (${component}): ${path}")
    endif()
  endforeach()
endforeach()

set(WITH_IDENTIFICATION TRUE)
check_consumer(${prefix} ${WORK_DIR}/build)
if(WITH_SIMBODY)
  # Asked for by name, the components must resolve their dependencies through the config.
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build-components -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DGRAVCOMP_COMPONENTS=urdf\;simbody "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}")
endif()
message(STATUS "installed package works:\n${last_output}")
