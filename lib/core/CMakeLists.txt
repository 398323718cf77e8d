# The core: Eigen only. The common link counts are compiled in (see src/instantiations.cpp).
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

install(TARGETS gravcomp EXPORT gravcompTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gravcomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gravcompTargets NAMESPACE gravcomp:: DESTINATION ${GRAVCOMP_CMAKE_DIR})
