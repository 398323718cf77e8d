add_executable(gravcomp-eval main.cpp)
target_link_libraries(gravcomp-eval PRIVATE gravcomp::gravcomp gravcomp::urdf gravcomp_cli)
target_compile_options(gravcomp-eval PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-eval)
