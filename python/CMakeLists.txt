# The Python module gravcomp._gravcomp (nanobind), linked to the static layers that were built:
# the core and identification always, the URDF loader when urdfdom was found, the log reader
# (gravcomp::logs) when LCM was. In the build tree it lands in build/python/gravcomp beside copies
# of the package's Python files, so that PYTHONPATH=build/python imports it; installed (component
# python) it goes into gravcomp/.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_found)
  if(NOT nanobind_found EQUAL 0)
    message(FATAL_ERROR "gravcomp: GRAVCOMP_BUILD_PYTHON needs nanobind in ${Python_EXECUTABLE} "
                        "(pip install nanobind), or -Dnanobind_DIR=...")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_gravcomp NB_STATIC
  src/module.cpp
  src/arrays.cpp
  src/arm.cpp
  src/arm_bindings.cpp
  src/batch_bindings.cpp
  src/analysis_bindings.cpp
  src/identify_bindings.cpp
  src/bench_bindings.cpp
  src/log_bindings.cpp)
target_link_libraries(_gravcomp PRIVATE gravcomp::gravcomp gravcomp::identification Python::NumPy)
if(TARGET gravcomp_urdf)
  target_link_libraries(_gravcomp PRIVATE gravcomp::urdf)
  target_compile_definitions(_gravcomp PRIVATE GRAVCOMP_PYTHON_HAS_URDF=1)
endif()
if(TARGET gravcomp_logs)
  target_link_libraries(_gravcomp PRIVATE gravcomp::logs)
  target_compile_definitions(_gravcomp PRIVATE GRAVCOMP_PYTHON_HAS_LCM=1)
endif()
target_compile_options(_gravcomp PRIVATE -Wall -Wextra)
# numpy's headers before Python's: Debian links a numpy/ into /usr/include/python3.X, which would
# otherwise win over the numpy of the Python building the module (a NumPy 1 module does not load
# under NumPy 2).
target_include_directories(_gravcomp BEFORE PRIVATE ${Python_NumPy_INCLUDE_DIRS})

set(package_dir ${PROJECT_BINARY_DIR}/python/gravcomp)
set_target_properties(_gravcomp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The package's Python files beside the module, copied again whenever one changes.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gravcomp/*.py)
set(copied_files)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} DEPENDS ${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} ${package_dir}/${name})
  list(APPEND copied_files ${package_dir}/${name})
endforeach()
add_custom_target(gravcomp_python_files ALL DEPENDS ${copied_files})
add_dependencies(_gravcomp gravcomp_python_files)

install(TARGETS _gravcomp LIBRARY DESTINATION gravcomp COMPONENT python)

# The pytest suite, one ctest test per file, against the module in the build tree and the CLIs
# beside it (build/bin). Needs pytest and numpy in the same Python.
if(GRAVCOMP_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRAVCOMP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRAVCOMP_BINARY_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
endif()

# The README's `pip install .` into a fresh venv, offline from the wheelhouse of
# scripts/python-env.sh (GRAVCOMP_PYTHON_WHEELS; default build/python-wheels when it is there).
set(GRAVCOMP_PYTHON_WHEELS "${PROJECT_BINARY_DIR}/python-wheels" CACHE PATH "Wheels of nanobind, scikit-build-core and numpy")
if(GRAVCOMP_BUILD_TESTS AND EXISTS "${GRAVCOMP_PYTHON_WHEELS}")
  add_test(NAME python.pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${PROJECT_SOURCE_DIR} ${GRAVCOMP_PYTHON_WHEELS}
                   ${Python_EXECUTABLE} ${PROJECT_BINARY_DIR}/python-pip-install)
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 1500 PASS_REGULAR_EXPRESSION "installed gravcomp from the source tree")
elseif(GRAVCOMP_BUILD_TESTS)
  message(STATUS "gravcomp: no wheelhouse at ${GRAVCOMP_PYTHON_WHEELS} (bash scripts/python-env.sh makes one): "
                 "no python.pip_install test")
endif()
