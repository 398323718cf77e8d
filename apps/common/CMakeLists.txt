# Command-line parsing shared by every app (no LCM).
add_library(gravcomp_cli STATIC command_line.cpp python_plot.cpp realtime.cpp)
target_include_directories(gravcomp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_cli PUBLIC gravcomp::gravcomp)
target_compile_options(gravcomp_cli PRIVATE -Wall -Wextra)

if(TARGET gravcomp_simbody)
  # Arguments of the apps that simulate a robot (the plant, the experiments).
  add_library(gravcomp_sim_cli STATIC attach_arguments.cpp cable_arguments.cpp push_argument.cpp robot_arguments.cpp)
  target_link_libraries(gravcomp_sim_cli PUBLIC gravcomp_cli gravcomp::simbody)
  target_compile_options(gravcomp_sim_cli PRIVATE -Wall -Wextra)
endif()

if(NOT TARGET gravcomp_lcmtypes)
  return()
endif()
# Helpers shared by the LCM apps: openLcm(), utimeNow(), and the channel names
# (<gravcomp_lcm/channels.hpp>, through gravcomp::lcmtypes).
add_library(gravcomp_lcm_common STATIC lcm_common.cpp)
add_library(gravcomp::lcm_common ALIAS gravcomp_lcm_common)
target_include_directories(gravcomp_lcm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gravcomp_lcm_common PUBLIC gravcomp::lcmtypes)
target_compile_options(gravcomp_lcm_common PRIVATE -Wall -Wextra)
