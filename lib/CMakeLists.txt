# The core: Eigen only. The common link counts are compiled in (see instantiations.cpp).
add_library(gravcomp
  src/chain_spec.cpp
  src/dh.cpp
  src/instantiations.cpp
  src/raven.cpp)
add_library(gravcomp::gravcomp ALIAS gravcomp)
target_include_directories(gravcomp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gravcomp PUBLIC Eigen3::Eigen)
target_compile_features(gravcomp PUBLIC cxx_std_17)
target_compile_options(gravcomp PRIVATE -Wall -Wextra)

# The URDF loader: urdfdom stays behind its .cpp.
add_library(gravcomp_urdf src/urdf_loader.cpp)
add_library(gravcomp::urdf ALIAS gravcomp_urdf)
set_target_properties(gravcomp_urdf PROPERTIES EXPORT_NAME urdf)
target_link_libraries(gravcomp_urdf PUBLIC gravcomp PRIVATE urdfdom::urdfdom_model)
target_include_directories(gravcomp_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_options(gravcomp_urdf PRIVATE -Wall -Wextra)

install(TARGETS gravcomp gravcomp_urdf EXPORT gravcompTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
