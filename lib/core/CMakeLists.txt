# The core: Eigen only. The common link counts are compiled in (see src/instantiations.cpp).
gravcomp_add_component(core
  SOURCES
    src/chain_spec.cpp
    src/describe.cpp
    src/dh.cpp
    src/envelope.cpp
    src/envelope_report.cpp
    src/instantiations.cpp
    src/number_list.cpp
    src/raven.cpp
    src/text.cpp
    src/batch_baseline.cpp
    src/trig_dispatch.cpp
  PUBLIC Eigen3::Eigen)
target_compile_features(gravcomp PUBLIC cxx_std_17)
# The batch kernels and the array sines for wider instruction sets, each in its own file with its
# own flags, called only when the CPU has them (batch_baseline.cpp and trig_dispatch.cpp dispatch).
# Hidden, so that a shared libgravcomp exports nothing compiled for them: a program can never bind
# to an AVX2 copy of an inline function through the library.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(gravcomp PRIVATE src/batch_avx2.cpp src/batch_avx512.cpp src/trig_avx2.cpp)
  set_source_files_properties(src/batch_avx2.cpp src/trig_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-fvisibility=hidden")
  set_source_files_properties(src/batch_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx2;-mfma;-fvisibility=hidden")
  set_source_files_properties(src/batch_baseline.cpp src/trig_dispatch.cpp PROPERTIES COMPILE_DEFINITIONS GRAVCOMP_BATCH_X86)
endif()
