# URDF loading, the shipped RAVEN II URDFs, a KDL cross-check and the gravcomp-eval command line.

gravcomp_add_test(urdf_raven_test SOURCES raven_urdf_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_robustness_test SOURCES urdf_robustness_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)

# The command-line tool, run as a process.
if(TARGET gravcomp-eval)
  gravcomp_add_test(urdf_eval_cli_test SOURCES eval_cli_test.cpp LIBS gravcomp::gravcomp)
  add_dependencies(urdf_eval_cli_test gravcomp-eval)
  target_compile_definitions(urdf_eval_cli_test PRIVATE GRAVCOMP_EVAL_EXE="$<TARGET_FILE:gravcomp-eval>")
endif()

# --- cross-check against Orocos KDL (optional) ---------------------------------------------------
# orocos_kdl has a plain CMake config (orocos_kdl_INCLUDE_DIRS / orocos_kdl_LIBRARIES). kdl_parser's
# catkin-style config is not used: it find_package()s urdf REQUIRED, which pulls in pluginlib and
# ament_cmake_core, and ament_cmake_core runs Python3 to import ament_package and stops the whole
# configure with a FATAL_ERROR (QUIET cannot catch it) when the first python3 on PATH lacks it (a
# pyenv or venv python, say). Its header and library are all this test needs, so find those directly.
find_package(orocos_kdl QUIET)
find_path(GRAVCOMP_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(GRAVCOMP_KDL_PARSER_LIBRARY kdl_parser)
find_path(GRAVCOMP_TINYXML_INCLUDE_DIR tinyxml.h)   # kdl_parser.hpp includes tinyxml.h and tinyxml2.h
find_path(GRAVCOMP_TINYXML2_INCLUDE_DIR tinyxml2.h)
mark_as_advanced(GRAVCOMP_KDL_PARSER_INCLUDE_DIR GRAVCOMP_KDL_PARSER_LIBRARY GRAVCOMP_TINYXML_INCLUDE_DIR
                 GRAVCOMP_TINYXML2_INCLUDE_DIR)
if(orocos_kdl_FOUND AND GRAVCOMP_KDL_PARSER_INCLUDE_DIR AND GRAVCOMP_KDL_PARSER_LIBRARY
   AND GRAVCOMP_TINYXML_INCLUDE_DIR AND GRAVCOMP_TINYXML2_INCLUDE_DIR)
  gravcomp_add_test(urdf_kdl_crosscheck_test SOURCES kdl_crosscheck_test.cpp
                    LIBS gravcomp::gravcomp gravcomp::urdf ${GRAVCOMP_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
  target_include_directories(urdf_kdl_crosscheck_test SYSTEM PRIVATE
    ${orocos_kdl_INCLUDE_DIRS} ${GRAVCOMP_KDL_PARSER_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
    ${GRAVCOMP_TINYXML_INCLUDE_DIR} ${GRAVCOMP_TINYXML2_INCLUDE_DIR})
else()
  message(STATUS "gravcomp: Orocos KDL or kdl_parser not found (liborocos-kdl-dev, libkdl-parser-dev): "
                 "skipping the KDL cross-check test")
endif()
