# gravcomp-log: check LCM logs of the apps, turn them into CSV files (the reading is gravcomp::logs).
add_executable(gravcomp-log main.cpp)
target_link_libraries(gravcomp-log PRIVATE gravcomp_cli gravcomp::logs)
target_compile_options(gravcomp-log PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-log)
