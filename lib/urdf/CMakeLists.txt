# The URDF loader, and identification from holds written back into a URDF: urdfdom stays behind
# its .cpp files.
find_package(Threads REQUIRED)  # the parser runs urdfdom on a thread with a large stack
gravcomp_add_component(urdf
  SOURCES src/urdf_loader.cpp src/urdf_parse.cpp src/urdf_tree.cpp src/urdf_inertials.cpp src/urdf_model_error.cpp
          src/identified_urdf.cpp src/identify_run.cpp src/identify_summary.cpp
  PUBLIC gravcomp gravcomp_identification
  PRIVATE urdfdom::urdfdom_model Threads::Threads)
target_include_directories(gravcomp_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
