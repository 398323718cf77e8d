# The core: Eigen only. The common link counts are compiled in (see src/instantiations.cpp).
add_library(gravcomp
  src/chain_spec.cpp
  src/dh.cpp
  src/envelope.cpp
  src/instantiations.cpp
  src/number_list.cpp
  src/raven.cpp
  src/text.cpp
  src/batch_baseline.cpp
  src/trig_dispatch.cpp)
add_library(gravcomp::gravcomp ALIAS gravcomp)
# The batch kernels and the array sines for wider instruction sets, each in its own file with its
# own flags, called only when the CPU has them (batch_baseline.cpp and trig_dispatch.cpp dispatch).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(gravcomp PRIVATE src/batch_avx2.cpp src/batch_avx512.cpp src/trig_avx2.cpp)
  set_source_files_properties(src/batch_avx2.cpp src/trig_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/batch_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx2;-mfma")
  set_source_files_properties(src/batch_baseline.cpp src/trig_dispatch.cpp PROPERTIES COMPILE_DEFINITIONS GRAVCOMP_BATCH_X86)
endif()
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
