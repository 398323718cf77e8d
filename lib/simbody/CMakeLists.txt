# The Simbody validation harness: the URDF as a Simbody multibody on a prescribed moving base.
add_library(gravcomp_simbody
  src/signal.cpp
  src/base_motion.cpp
  src/harness.cpp
  src/plant.cpp
  src/simbody_model.cpp
  src/robot_preset.cpp
  src/closed_loop.cpp)
add_library(gravcomp::simbody ALIAS gravcomp_simbody)
set_target_properties(gravcomp_simbody PROPERTIES EXPORT_NAME simbody)
target_include_directories(gravcomp_simbody PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp_simbody PUBLIC gravcomp gravcomp_control gravcomp_urdf PRIVATE ${Simbody_LIBRARIES} urdfdom::urdfdom_model)
# The loader's quiet urdfdom parser, shared with the harness (private to the library).
target_include_directories(gravcomp_simbody PRIVATE ${Simbody_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
                           ${PROJECT_SOURCE_DIR}/lib/urdf/src)
# Debian's Simbody is built without NDEBUG and its State layout depends on it (docs/design.md §4).
set_source_files_properties(src/harness.cpp src/plant.cpp src/simbody_model.cpp
                            PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
target_compile_options(gravcomp_simbody PRIVATE -Wall -Wextra)

install(TARGETS gravcomp_simbody EXPORT gravcompSimbodyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gravcompSimbodyTargets NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR})
