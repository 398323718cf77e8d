add_executable(gravcomp-envelope main.cpp envelope_plot.cpp)
target_link_libraries(gravcomp-envelope PRIVATE gravcomp::gravcomp gravcomp::urdf gravcomp_cli)
target_compile_options(gravcomp-envelope PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-envelope)
