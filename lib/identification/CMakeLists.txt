# Identification of the mass parameters and the sensor's mounting from static holds (Eigen only).
add_library(gravcomp_identification
  src/cross_validation.cpp
  src/exciting_poses.cpp
  src/mounting.cpp
  src/solve.cpp)
add_library(gravcomp::identification ALIAS gravcomp_identification)
set_target_properties(gravcomp_identification PROPERTIES EXPORT_NAME identification)
target_include_directories(gravcomp_identification PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp_identification PUBLIC gravcomp)
target_compile_options(gravcomp_identification PRIVATE -Wall -Wextra)

install(TARGETS gravcomp_identification EXPORT gravcompIdentificationTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gravcompIdentificationTargets NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR})
