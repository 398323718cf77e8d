# The URDF loader: urdfdom stays behind its .cpp files.
find_package(Threads REQUIRED)  # the parser runs urdfdom on a thread with a large stack
add_library(gravcomp_urdf src/urdf_loader.cpp src/urdf_parse.cpp src/urdf_tree.cpp src/urdf_inertials.cpp src/urdf_model_error.cpp)
add_library(gravcomp::urdf ALIAS gravcomp_urdf)
set_target_properties(gravcomp_urdf PROPERTIES EXPORT_NAME urdf)
target_include_directories(gravcomp_urdf PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp_urdf PUBLIC gravcomp PRIVATE urdfdom::urdfdom_model Threads::Threads)
target_include_directories(gravcomp_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_options(gravcomp_urdf PRIVATE -Wall -Wextra)

install(TARGETS gravcomp_urdf EXPORT gravcompUrdfTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gravcompUrdfTargets NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR})
