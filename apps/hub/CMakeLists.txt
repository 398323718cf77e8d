# gravcomp-hub: LCM tcpq hub on loopback (no LCM library needed: it speaks the wire protocol). The
# pattern matcher and the request parser are a library of their own, for the tests and fuzzers.
add_library(gravcomp_hub_core STATIC channel_pattern.cpp requests.cpp hub.cpp)
target_include_directories(gravcomp_hub_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_hub_core PRIVATE gravcomp::gravcomp)  # text.hpp
target_compile_options(gravcomp_hub_core PRIVATE -Wall -Wextra)

add_executable(gravcomp-hub main.cpp)
target_link_libraries(gravcomp-hub PRIVATE gravcomp_hub_core gravcomp_cli)
target_compile_options(gravcomp-hub PRIVATE -Wall -Wextra)
gravcomp_install_program(gravcomp-hub)
