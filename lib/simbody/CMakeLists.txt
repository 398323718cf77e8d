# The Simbody validation harness: the URDF as a Simbody multibody on a prescribed moving base.
gravcomp_add_component(simbody
  SOURCES
    src/signal.cpp
    src/base_motion.cpp
    src/harness.cpp
    src/plant.cpp
    src/cable_drive.cpp
    src/payloads.cpp
    src/simbody_model.cpp
    src/urdf_reading.cpp
    src/robot_preset.cpp
    src/closed_loop.cpp
  PUBLIC gravcomp gravcomp_control gravcomp_urdf
  PRIVATE ${Simbody_LIBRARIES} urdfdom::urdfdom_model)
# urdfdom's model comes from the URDF layer's public parseUrdfModel() (gravcomp/urdf_model.hpp).
target_include_directories(gravcomp_simbody PRIVATE ${Simbody_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
# Debian's Simbody is built without NDEBUG and its State layout depends on it (docs/design.md §4).
set_source_files_properties(src/harness.cpp src/plant.cpp src/cable_drive.cpp src/payloads.cpp src/simbody_model.cpp src/urdf_reading.cpp
                            PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
