# Command-line parsing shared by every app (no LCM).
add_library(gravcomp_cli STATIC command_line.cpp realtime.cpp)
target_include_directories(gravcomp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_cli PUBLIC gravcomp::gravcomp)
target_compile_options(gravcomp_cli PRIVATE -Wall -Wextra)

if(NOT TARGET gravcomp_lcmtypes)
  return()
endif()
# Helpers shared by the LCM apps: openLcm(), utimeNow(), channel names (channels.hpp).
add_library(gravcomp_lcm_common STATIC lcm_common.cpp)
add_library(gravcomp::lcm_common ALIAS gravcomp_lcm_common)
target_include_directories(gravcomp_lcm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_lcm_common PUBLIC gravcomp::lcmtypes)
target_compile_options(gravcomp_lcm_common PRIVATE -Wall -Wextra)
