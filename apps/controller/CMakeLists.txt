# gravcomp-controller: gravcomp::control behind LCM. The adapter (messages <-> the library) is a
# small library of its own, for the tests and benchmarks that drive it.
add_library(gravcomp_controller_lcm STATIC lcm_adapter.cpp run_summary.cpp)
target_include_directories(gravcomp_controller_lcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_controller_lcm PUBLIC gravcomp::control gravcomp::lcmtypes)
target_compile_options(gravcomp_controller_lcm PRIVATE -Wall -Wextra)

add_executable(gravcomp-controller main.cpp controller_options.cpp)
target_link_libraries(gravcomp-controller PRIVATE gravcomp_controller_lcm gravcomp::identification gravcomp::urdf gravcomp::lcm_common gravcomp_cli Threads::Threads)
target_compile_definitions(gravcomp-controller PRIVATE GRAVCOMP_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/urdf/raven_left.urdf")
target_compile_options(gravcomp-controller PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-controller)
