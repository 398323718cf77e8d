# Installs the build tree, then configures, builds and runs examples/consumer against it.
add_test(NAME packaging.installed_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/packaging-test
    -DGENERATOR=${CMAKE_GENERATOR}
    -DWITH_URDF=$<TARGET_EXISTS:gravcomp_urdf>
    -DWITH_SIMBODY=$<TARGET_EXISTS:gravcomp_simbody>
    "-DCONSUMER_FLAGS=$<$<BOOL:${GRAVCOMP_SANITIZE}>:-fsanitize=address,undefined -fno-sanitize=vptr>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_consumer.cmake)
set_tests_properties(packaging.installed_consumer PROPERTIES TIMEOUT 300)

# The core header pulls in only Eigen and the standard library.
get_target_property(EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME packaging.core_header_is_eigen_only
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DINCLUDES=${PROJECT_SOURCE_DIR}/lib/core/include|${EIGEN_INCLUDES}
    -DHEADER=gravcomp/gravcomp.hpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/header_dependencies.cmake)

# So does the control law's: another robot links it without any messaging library.
add_test(NAME packaging.control_header_is_eigen_only
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DINCLUDES=${PROJECT_SOURCE_DIR}/lib/core/include|${PROJECT_SOURCE_DIR}/lib/control/include|${EIGEN_INCLUDES}
    -DHEADER=gravcomp/control.hpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/header_dependencies.cmake)

# And identification's: a robot calibrates itself with Eigen alone.
add_test(NAME packaging.identification_header_is_eigen_only
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DINCLUDES=${PROJECT_SOURCE_DIR}/lib/core/include|${PROJECT_SOURCE_DIR}/lib/identification/include|${EIGEN_INCLUDES}
    -DHEADER=gravcomp/identification.hpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/header_dependencies.cmake)
