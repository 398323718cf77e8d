# The control law as a library (tests and benchmarks use it), and the app around it.
add_library(gravcomp_controller_core STATIC controller.cpp gains.cpp sensor_estimators.cpp targets.cpp run_summary.cpp)
target_include_directories(gravcomp_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_controller_core PUBLIC gravcomp::gravcomp gravcomp::lcmtypes)
target_compile_options(gravcomp_controller_core PRIVATE -Wall -Wextra)

add_executable(gravcomp-controller main.cpp controller_options.cpp)
target_link_libraries(gravcomp-controller PRIVATE gravcomp_controller_core gravcomp::urdf gravcomp::lcm_common gravcomp_cli Threads::Threads)
target_compile_definitions(gravcomp-controller PRIVATE GRAVCOMP_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/urdf/raven_left.urdf")
target_compile_options(gravcomp-controller PRIVATE -Wall -Wextra)
install(TARGETS gravcomp-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
