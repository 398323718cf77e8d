# Fuzz targets: test/fuzz/fuzz_NAME.cpp, each with a seed corpus (corpus/NAME) and every input
# that ever crashed it (regressions/NAME). Normally each is built with replay_main.cpp and ctest
# runs it on both directories (under the sanitizers too, in scripts/test.sh). With
# -DGRAVCOMP_FUZZ=ON and clang they are libFuzzer programs instead: scripts/fuzz.sh runs them.
function(gravcomp_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(GRAVCOMP_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz.${name}.corpus_and_regressions
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  target_compile_options(fuzz_${name} PRIVATE -Wall -Wextra)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz-bin)
endfunction()

if(TARGET gravcomp_urdf)
  gravcomp_fuzz_target(urdf LIBS gravcomp::urdf)
endif()
if(TARGET gravcomp_controller_lcm)
  gravcomp_fuzz_target(control LIBS gravcomp_controller_lcm)
endif()
if(TARGET gravcomp_hub_core)
  gravcomp_fuzz_target(hub LIBS gravcomp_hub_core)
endif()
if(TARGET gravcomp_simbody)
  gravcomp_fuzz_target(motion LIBS gravcomp::simbody)
endif()
