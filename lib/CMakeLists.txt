# The core: Eigen only. The common link counts are compiled in (see instantiations.cpp).
add_library(gravcomp
  src/chain_spec.cpp
  src/dh.cpp
  src/instantiations.cpp
  src/number_list.cpp
  src/raven.cpp)
add_library(gravcomp::gravcomp ALIAS gravcomp)
target_include_directories(gravcomp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp PUBLIC Eigen3::Eigen)
target_compile_features(gravcomp PUBLIC cxx_std_17)
target_compile_options(gravcomp PRIVATE -Wall -Wextra)

# The URDF loader: urdfdom stays behind its .cpp.
add_library(gravcomp_urdf src/urdf_loader.cpp src/urdf_parse.cpp src/urdf_tree.cpp)
add_library(gravcomp::urdf ALIAS gravcomp_urdf)
set_target_properties(gravcomp_urdf PROPERTIES EXPORT_NAME urdf)
find_package(Threads REQUIRED)  # the parser runs urdfdom on a thread with a large stack
target_link_libraries(gravcomp_urdf PUBLIC gravcomp PRIVATE urdfdom::urdfdom_model Threads::Threads)
target_include_directories(gravcomp_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_options(gravcomp_urdf PRIVATE -Wall -Wextra)

install(TARGETS gravcomp gravcomp_urdf EXPORT gravcompTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The Simbody validation harness: the URDF as a Simbody multibody on a prescribed moving base.
find_package(Simbody REQUIRED)
add_library(gravcomp_simbody
  src/simbody/signal.cpp
  src/simbody/base_motion.cpp
  src/simbody/harness.cpp
  src/simbody/plant.cpp
  src/simbody/simbody_model.cpp)
add_library(gravcomp::simbody ALIAS gravcomp_simbody)
set_target_properties(gravcomp_simbody PROPERTIES EXPORT_NAME simbody)
target_link_libraries(gravcomp_simbody PUBLIC gravcomp PRIVATE gravcomp_urdf ${Simbody_LIBRARIES} urdfdom::urdfdom_model)
target_include_directories(gravcomp_simbody PRIVATE ${Simbody_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
# Debian's Simbody is built without NDEBUG and its State layout depends on it (docs/design.md §4).
set_source_files_properties(src/simbody/harness.cpp src/simbody/plant.cpp src/simbody/simbody_model.cpp
                            PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
target_compile_options(gravcomp_simbody PRIVATE -Wall -Wextra)
install(TARGETS gravcomp_simbody EXPORT gravcompTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
