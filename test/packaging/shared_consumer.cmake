# cmake -P script: a second, small build of this source tree with BUILD_SHARED_LIBS=ON, of the
# core, the control law and (when WITH_URDF) the URDF loader, which the consumer's control loop
# reads its arm with (and the identification it links); no Simbody, apps, tests or benchmarks.
# Each layer is installed by its own component, then examples/consumer is built against the
# shared libraries and run (its programs for the layers installed). Unoptimized: only linking and loading are
# under test here, and the suite tests the optimized code.
include(${CMAKE_CURRENT_LIST_DIR}/consumer_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/shared-build)
set(unoptimized -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0)

set(layers core control)
set(targets gravcomp gravcomp_control)
set(no_urdfdom)
if(WITH_URDF)
  list(APPEND layers identification urdf)
  list(APPEND targets gravcomp_identification gravcomp_urdf)
else()
  set(no_urdfdom -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON)
endif()
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G ${GENERATOR} ${unoptimized}
    -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DBUILD_SHARED_LIBS=ON -DGRAVCOMP_SANITIZE=${SANITIZE}
    -DGRAVCOMP_BUILD_APPS=OFF -DGRAVCOMP_BUILD_TESTS=OFF -DGRAVCOMP_BUILD_BENCHMARKS=OFF
    -DGRAVCOMP_BUILD_LCM_JAVA=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Simbody=ON ${no_urdfdom})
run(${CMAKE_COMMAND} --build ${build} --parallel 2 --target ${targets})
foreach(component ${layers} dev data)
  run(${CMAKE_COMMAND} --install ${build} --prefix ${prefix} --component ${component})
endforeach()

# Shared and versioned, with nothing static for the consumer to link instead, and only the
# layers asked for (identification only with the URDF loader, which links it).
foreach(layer ${layers} identification)
  if(layer STREQUAL "core")
    set(library gravcomp)
  else()
    set(library gravcomp_${layer})
  endif()
  file(GLOB shared ${prefix}/lib*/lib${library}.so.*.*.*)
  file(GLOB static ${prefix}/lib*/lib${library}.a)
  if(layer STREQUAL "identification" AND NOT WITH_URDF)
    if(shared OR EXISTS ${prefix}/lib/cmake/gravcomp/gravcompIdentificationTargets.cmake)
      message(FATAL_ERROR "identification was installed without its component")
    endif()
  elseif(NOT shared OR static)
    message(FATAL_ERROR "expected a shared lib${library}.so.VERSION and no archive; installed: ${shared} ${static}")
  endif()
endforeach()

set(WITH_IDENTIFICATION ${WITH_URDF})
set(WITH_SIMBODY FALSE)
set(CONSUMER_OPTIONS ${unoptimized})
check_consumer(${prefix} ${WORK_DIR}/consumer)
message(STATUS "the consumer runs on the shared libraries:\n${last_output}")
