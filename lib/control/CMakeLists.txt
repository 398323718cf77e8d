# The control law: the core plus the controller's safeguards (Eigen only, no messaging).
add_library(gravcomp_control
  src/controller.cpp
  src/flags.cpp
  src/mode.cpp
  src/raven_gains.cpp
  src/run_clock.cpp
  src/run_metrics.cpp
  src/sensor_estimators.cpp
  src/targets.cpp)
add_library(gravcomp::control ALIAS gravcomp_control)
set_target_properties(gravcomp_control PROPERTIES EXPORT_NAME control)
target_include_directories(gravcomp_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp_control PUBLIC gravcomp)
target_compile_options(gravcomp_control PRIVATE -Wall -Wextra)

install(TARGETS gravcomp_control EXPORT gravcompControlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gravcompControlTargets NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR})
