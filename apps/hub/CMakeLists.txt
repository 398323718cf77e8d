# gravcomp-hub: LCM tcpq hub on loopback (no LCM library needed: it speaks the wire protocol).
add_executable(gravcomp-hub main.cpp)
target_compile_options(gravcomp-hub PRIVATE -Wall -Wextra)
install(TARGETS gravcomp-hub RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
