# One recipe for the library's layers and the programs' installation.
#
# Install components (`cmake --install BUILD --component NAME`), so that a package or a wheel can
# take one part alone:
#   core, control, identification, urdf, simbody  that layer's library (static, or shared with
#         BUILD_SHARED_LIBS: the versioned file and its links) and its CMake targets file
#   dev   the headers and the package config: with it, find_package(gravcomp) finds the layers
#         that were installed
#   apps  the gravcomp-* programs
#   data  the example URDFs (share/gravcomp/urdf)

# The directory of the binary being loaded, in an RPATH.
if(APPLE)
  set(GRAVCOMP_ORIGIN "@loader_path")
else()
  set(GRAVCOMP_ORIGIN "$ORIGIN")
endif()

# gravcomp_add_component(<layer> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...])
#
# The layer lib/<layer>: target gravcomp_<layer> (the core: gravcomp), alias and exported name
# gravcomp::<layer> (the core: gravcomp::gravcomp), its include root lib/<layer>/include, and its
# own targets file, which gravcompConfig.cmake includes when installed. Static or shared by
# BUILD_SHARED_LIBS. Every symbol keeps default visibility: the public headers carry no export
# macros, and the core's explicit template instantiations are its ABI.
function(gravcomp_add_component layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  if(layer STREQUAL "core")
    set(target gravcomp)
    set(exported gravcomp)
    set(targets_file gravcompTargets)
  else()
    set(target gravcomp_${layer})
    set(exported ${layer})
    string(SUBSTRING ${layer} 0 1 first)
    string(SUBSTRING ${layer} 1 -1 rest)
    string(TOUPPER ${first} first)
    set(targets_file gravcomp${first}${rest}Targets)
  endif()

  add_library(${target} ${arg_SOURCES})
  add_library(gravcomp::${exported} ALIAS ${target})
  # SONAME libgravcomp*.so.0.1: the package promises compatibility within a minor version
  # (gravcompConfigVersion.cmake). $ORIGIN: an installed layer finds the layers below it beside
  # itself, wherever the tree (or a wheel) is unpacked.
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${exported}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "${GRAVCOMP_ORIGIN}")
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  target_compile_options(${target} PRIVATE -Wall -Wextra)

  install(TARGETS ${target} EXPORT ${targets_file}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${layer}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${layer}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${layer})
  install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
  install(EXPORT ${targets_file} NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR} COMPONENT ${layer})
endfunction()

# gravcomp_install_program(<target>): a gravcomp-* program into bin/, component apps; with shared
# layers it finds them in ../lib of wherever it is installed.
function(gravcomp_install_program target)
  set_target_properties(${target} PROPERTIES
    INSTALL_RPATH "${GRAVCOMP_ORIGIN}/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT apps)
endfunction()
