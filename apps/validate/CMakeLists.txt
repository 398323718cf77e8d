add_executable(gravcomp-validate main.cpp sweep.cpp)

target_link_libraries(gravcomp-validate PRIVATE gravcomp::gravcomp gravcomp::urdf gravcomp::simbody gravcomp_cli)
target_compile_definitions(gravcomp-validate PRIVATE GRAVCOMP_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/urdf/raven_left.urdf")
target_compile_options(gravcomp-validate PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-validate)
