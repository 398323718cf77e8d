add_executable(gravcomp-identify main.cpp report.cpp)
target_link_libraries(gravcomp-identify PRIVATE gravcomp::identification gravcomp::urdf gravcomp_cli)
target_compile_options(gravcomp-identify PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-identify)
