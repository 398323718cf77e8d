# cmake -P script: list every header ${HEADER} includes and fail on any outside Eigen, gravcomp
# and the C/C++ standard library.
string(REPLACE "|" ";" include_list "${INCLUDES}")
set(flags)
foreach(dir ${include_list})
  list(APPEND flags -I${dir})
endforeach()
# One probe file per header: ctest runs these checks in parallel, and a shared file would let one
# check compile another's header.
string(MAKE_C_IDENTIFIER "${HEADER}" probe_name)
set(probe ${CMAKE_CURRENT_BINARY_DIR}/header_probe_${probe_name}.cpp)
file(WRITE ${probe} "#include <${HEADER}>\n")
execute_process(COMMAND ${CXX} -std=c++17 -H -fsyntax-only ${flags} ${probe}
                RESULT_VARIABLE rc ERROR_VARIABLE trace OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${HEADER} does not compile on its own:\n${trace}")
endif()
string(REPLACE "\n" ";" lines "${trace}")
set(count 0)
foreach(line ${lines})
  if(NOT line MATCHES "^\\.+ (.*)$")
    continue()
  endif()
  set(path ${CMAKE_MATCH_1})
  math(EXPR count "${count} + 1")
  if(path MATCHES "/(eigen3|Eigen)/" OR path MATCHES "/gravcomp/" OR path MATCHES "^/usr/include/c\\+\\+/"
     OR path MATCHES "^/usr/lib/gcc/" OR path MATCHES "^/usr/include/[a-z0-9_]+-linux-gnu/"
     OR path MATCHES "^/usr/include/[^/]+\\.h$" OR path MATCHES "^/usr/include/(linux|asm-generic|bits|sys)/")
    continue()
  endif()
  message(FATAL_ERROR "${HEADER} pulls in a header outside Eigen and the standard library: ${path}")
endforeach()
if(count LESS 10)
  message(FATAL_ERROR "the include trace looks empty (${count} headers); the check would prove nothing")
endif()
message(STATUS "${HEADER}: ${count} headers, all Eigen / gravcomp / standard library")
