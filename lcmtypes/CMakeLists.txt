# LCM message types (package gravcomp_lcm): C++ headers and a Java jar, generated at build time.
#
# LCM 1.3.1 (Debian) ships no CMake config and its pkg-config file needs glib, so the pieces are
# found one by one. Results:
#   gravcomp_lcmtypes (alias gravcomp::lcmtypes)  INTERFACE library: generated headers, the
#                                                 channel names (include/gravcomp_lcm/channels.hpp)
#                                                 and liblcm; installed with the logs component
#   ${PROJECT_BINARY_DIR}/lcmtypes/cpp/gravcomp_lcm/*.hpp
#   ${PROJECT_BINARY_DIR}/lcmtypes/gravcomp_lcmtypes.jar  (for lcm-spy; built by default)
#   LCM_LOGGER_EXECUTABLE (cache)                 lcm-logger, used by the tests when present

option(GRAVCOMP_BUILD_LCM_JAVA "Build the Java classes of the LCM types (for lcm-spy)" ON)

find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp DOC "directory holding lcm/lcm-cpp.hpp")
find_library(LCM_LIBRARY NAMES lcm DOC "liblcm")
find_program(LCM_GEN_EXECUTABLE lcm-gen DOC "LCM's code generator")
# Debian's lcm-logger first: a `pip install lcm` puts a Python lcm-logger earlier on the PATH that
# runs the real one in a subprocess, so a SIGINT to it kills the logger mid-write.
find_program(LCM_LOGGER_EXECUTABLE lcm-logger PATHS /usr/bin NO_DEFAULT_PATH DOC "LCM's logger (optional: tests use it)")
find_program(LCM_LOGGER_EXECUTABLE lcm-logger DOC "LCM's logger (optional: tests use it)")
if(NOT LCM_INCLUDE_DIR OR NOT LCM_LIBRARY OR NOT LCM_GEN_EXECUTABLE)
  message(STATUS
    "gravcomp: LCM not found (liblcm-dev liblcm-bin; or set LCM_INCLUDE_DIR, LCM_LIBRARY, LCM_GEN_EXECUTABLE): "
    "skipping the LCM types, the hub, the plant, the controller and the log tools")
  return()
endif()

# C++: --cpp-std c++11 makes the int8 constants (lcmt_controller_status::MODE_*) `static constexpr`,
# i.e. inline in C++17; lcm-gen's default `static const` leaves them undefined when ODR-used (bound
# to a const&, as in EXPECT_EQ or std::max), which fails to link without optimization.
#
# One struct per file, named like the file, in package gravcomp_lcm: that fixes the output names.
file(GLOB GRAVCOMP_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT GRAVCOMP_LCM_FILES)
if(NOT GRAVCOMP_LCM_FILES)
  message(FATAL_ERROR "no *.lcm files in ${CMAKE_CURRENT_SOURCE_DIR}")
endif()
set(_cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(_java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
set(_hpp_files)
set(_java_files)
foreach(_lcm IN LISTS GRAVCOMP_LCM_FILES)
  get_filename_component(_type ${_lcm} NAME_WE)
  file(READ ${_lcm} _text)
  if(NOT _text MATCHES "package[ \t\r\n]+gravcomp_lcm[ \t\r\n]*;" OR
     NOT _text MATCHES "struct[ \t\r\n]+${_type}[ \t\r\n{]")
    message(FATAL_ERROR "${_lcm}: expected 'package gravcomp_lcm;' and 'struct ${_type}' (one struct per file, named like the file)")
  endif()
  list(APPEND _hpp_files ${_cpp_dir}/gravcomp_lcm/${_type}.hpp)
  list(APPEND _java_files ${_java_dir}/gravcomp_lcm/${_type}.java)
endforeach()

add_custom_command(OUTPUT ${_hpp_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_cpp_dir}
  COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-std c++11 --cpp-hpath ${_cpp_dir} ${GRAVCOMP_LCM_FILES}
  DEPENDS ${GRAVCOMP_LCM_FILES}
  COMMENT "lcm-gen: C++ headers of the gravcomp_lcm types"
  VERBATIM)
add_custom_target(gravcomp_lcmtypes_cpp DEPENDS ${_hpp_files})

# Older versions of the types that have since gained fields at their end (legacy/): C++ only, for
# gravcomp::logs to read logs written with them. LCM's fingerprint does not depend on a struct's
# name, so each keeps its old fingerprint under a new name.
file(GLOB GRAVCOMP_LCM_LEGACY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/legacy/*.lcm)
list(SORT GRAVCOMP_LCM_LEGACY_FILES)
set(_legacy_dir ${CMAKE_CURRENT_BINARY_DIR}/legacy_cpp)
set(_legacy_hpp_files)
foreach(_lcm IN LISTS GRAVCOMP_LCM_LEGACY_FILES)
  get_filename_component(_type ${_lcm} NAME_WE)
  list(APPEND _legacy_hpp_files ${_legacy_dir}/gravcomp_lcm/${_type}.hpp)
endforeach()
add_custom_command(OUTPUT ${_legacy_hpp_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_legacy_dir}
  COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-std c++11 --cpp-hpath ${_legacy_dir} ${GRAVCOMP_LCM_LEGACY_FILES}
  DEPENDS ${GRAVCOMP_LCM_LEGACY_FILES}
  COMMENT "lcm-gen: C++ headers of the older gravcomp_lcm types"
  VERBATIM)
add_custom_target(gravcomp_lcmtypes_legacy_cpp DEPENDS ${_legacy_hpp_files})
set(GRAVCOMP_LCM_LEGACY_INCLUDE_DIR ${_legacy_dir} CACHE INTERNAL "")

add_library(gravcomp_lcmtypes INTERFACE)
add_library(gravcomp::lcmtypes ALIAS gravcomp_lcmtypes)
add_dependencies(gravcomp_lcmtypes gravcomp_lcmtypes_cpp)
target_include_directories(gravcomp_lcmtypes INTERFACE
  $<BUILD_INTERFACE:${_cpp_dir}> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> ${LCM_INCLUDE_DIR})
target_link_libraries(gravcomp_lcmtypes INTERFACE ${LCM_LIBRARY})
target_compile_features(gravcomp_lcmtypes INTERFACE cxx_std_17)
# LCM's lcm_coretypes.h decodes a double through an int64_t pointer to it. Under strict aliasing
# GCC may keep the double it had before (seen at -O2: every double of a decoded status read 0),
# so whatever includes the generated types compiles without that assumption.
target_compile_options(gravcomp_lcmtypes INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-strict-aliasing>)
# Installed with gravcomp::logs (lib/logs), which needs it, in that component's targets file. LCM
# itself is named by its absolute paths (it ships no CMake config): an installed gravcomp::lcmtypes
# needs LCM where this build found it.
set_target_properties(gravcomp_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)
install(TARGETS gravcomp_lcmtypes EXPORT gravcompLogsTargets)
install(DIRECTORY ${_cpp_dir}/gravcomp_lcm include/gravcomp_lcm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT logs
        FILES_MATCHING PATTERN "*.hpp")

if(GRAVCOMP_BUILD_LCM_JAVA)
  find_package(Java COMPONENTS Development)
  find_file(LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java DOC "LCM's Java library")
  if(NOT Java_JAVAC_EXECUTABLE OR NOT Java_JAR_EXECUTABLE OR NOT LCM_JAR)
    message(FATAL_ERROR
      "the Java LCM types need a JDK (javac: ${Java_JAVAC_EXECUTABLE}, jar: ${Java_JAR_EXECUTABLE}) and "
      "LCM's lcm.jar (${LCM_JAR}). On Debian: apt-get install default-jdk-headless liblcm-java; "
      "or configure with -DGRAVCOMP_BUILD_LCM_JAVA=OFF.")
  endif()
  set(_classes_dir ${CMAKE_CURRENT_BINARY_DIR}/java-classes)
  set(GRAVCOMP_LCMTYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/gravcomp_lcmtypes.jar CACHE INTERNAL "")
  add_custom_command(OUTPUT ${GRAVCOMP_LCMTYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_java_dir} ${_classes_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_java_dir} ${_classes_dir}
    COMMAND ${LCM_GEN_EXECUTABLE} -j --jpath ${_java_dir} ${GRAVCOMP_LCM_FILES}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR} -d ${_classes_dir} ${_java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${GRAVCOMP_LCMTYPES_JAR} -C ${_classes_dir} .
    DEPENDS ${GRAVCOMP_LCM_FILES}
    COMMENT "lcm-gen -j, javac, jar: gravcomp_lcmtypes.jar"
    VERBATIM)
  add_custom_target(gravcomp_lcmtypes_java ALL DEPENDS ${GRAVCOMP_LCMTYPES_JAR})
endif()
