# gravcomp-log: check LCM logs of the apps, turn them into CSV files.
add_executable(gravcomp-log main.cpp messages.cpp holds.cpp)
target_link_libraries(gravcomp-log PRIVATE gravcomp_cli gravcomp::lcm_common gravcomp::lcmtypes gravcomp::gravcomp)
target_compile_options(gravcomp-log PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-log)
