# Orocos KDL and kdl_parser, for the cross-check test and the comparison benchmark (optional).
# Defines the INTERFACE target gravcomp_kdl when both are found, else says so once.
#
# orocos_kdl has a plain CMake config (orocos_kdl_INCLUDE_DIRS / orocos_kdl_LIBRARIES). kdl_parser's
# catkin-style config is not used: it find_package()s urdf REQUIRED, which pulls in pluginlib and
# ament_cmake_core, and ament_cmake_core runs Python3 to import ament_package and stops the whole
# configure with a FATAL_ERROR (QUIET cannot catch it) when the first python3 on PATH lacks it (a
# pyenv or venv python, say). Its header and library are all we need, so find those directly.
get_property(gravcomp_kdl_checked GLOBAL PROPERTY GRAVCOMP_KDL_CHECKED)
if(gravcomp_kdl_checked)
  return()
endif()
set_property(GLOBAL PROPERTY GRAVCOMP_KDL_CHECKED TRUE)
find_package(orocos_kdl QUIET)
find_path(GRAVCOMP_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(GRAVCOMP_KDL_PARSER_LIBRARY kdl_parser)
find_path(GRAVCOMP_TINYXML_INCLUDE_DIR tinyxml.h)   # kdl_parser.hpp includes tinyxml.h and tinyxml2.h
find_path(GRAVCOMP_TINYXML2_INCLUDE_DIR tinyxml2.h)
mark_as_advanced(GRAVCOMP_KDL_PARSER_INCLUDE_DIR GRAVCOMP_KDL_PARSER_LIBRARY GRAVCOMP_TINYXML_INCLUDE_DIR
                 GRAVCOMP_TINYXML2_INCLUDE_DIR)
if(orocos_kdl_FOUND AND GRAVCOMP_KDL_PARSER_INCLUDE_DIR AND GRAVCOMP_KDL_PARSER_LIBRARY
   AND GRAVCOMP_TINYXML_INCLUDE_DIR AND GRAVCOMP_TINYXML2_INCLUDE_DIR)
  add_library(gravcomp_kdl INTERFACE IMPORTED GLOBAL)
  target_link_libraries(gravcomp_kdl INTERFACE ${GRAVCOMP_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
  target_include_directories(gravcomp_kdl SYSTEM INTERFACE
    ${orocos_kdl_INCLUDE_DIRS} ${GRAVCOMP_KDL_PARSER_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
    ${GRAVCOMP_TINYXML_INCLUDE_DIR} ${GRAVCOMP_TINYXML2_INCLUDE_DIR})
else()
  message(STATUS "gravcomp: Orocos KDL or kdl_parser not found (liborocos-kdl-dev, libkdl-parser-dev): "
                 "no KDL cross-check test, no KDL cases in the benchmark")
endif()
