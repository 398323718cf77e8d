# Command-line parsing shared by the apps.
add_library(gravcomp_cli_args STATIC arguments.cpp)
target_include_directories(gravcomp_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gravcomp_cli_args PRIVATE -Wall -Wextra)

add_executable(gravcomp-eval main.cpp)
target_link_libraries(gravcomp-eval PRIVATE gravcomp::gravcomp gravcomp::urdf gravcomp_cli_args)
target_compile_options(gravcomp-eval PRIVATE -Wall -Wextra)
install(TARGETS gravcomp-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
