# URDF loading, the shipped RAVEN II URDFs, a KDL cross-check and the gravcomp-eval command line.

gravcomp_add_test(urdf_raven_test SOURCES raven_urdf_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_robustness_test SOURCES urdf_robustness_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_inertials_test SOURCES urdf_inertials_test.cpp model_error_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
gravcomp_add_test(urdf_model_test SOURCES urdf_model_test.cpp LIBS gravcomp::urdf urdfdom::urdfdom_model)

# The command-line tool, run as a process.
if(TARGET gravcomp-eval)
  gravcomp_add_test(urdf_eval_cli_test SOURCES eval_cli_test.cpp LIBS gravcomp::gravcomp)
  add_dependencies(urdf_eval_cli_test gravcomp-eval)
  target_compile_definitions(urdf_eval_cli_test PRIVATE GRAVCOMP_EVAL_EXE="$<TARGET_FILE:gravcomp-eval>")
endif()
if(TARGET gravcomp-envelope)
  gravcomp_add_test(urdf_envelope_tool_test SOURCES envelope_tool_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf gravcomp_testing_support)
  add_dependencies(urdf_envelope_tool_test gravcomp-envelope)
  target_compile_definitions(urdf_envelope_tool_test PRIVATE GRAVCOMP_ENVELOPE_EXE="$<TARGET_FILE:gravcomp-envelope>")
endif()
# The core's texts (describeChain, envelopeText / envelopeJson) as a library, and as the tools print them.
if(TARGET gravcomp-eval AND TARGET gravcomp-envelope)
  gravcomp_add_test(urdf_library_text_test SOURCES library_text_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf)
  add_dependencies(urdf_library_text_test gravcomp-eval gravcomp-envelope)
  target_compile_definitions(urdf_library_text_test PRIVATE GRAVCOMP_EVAL_EXE="$<TARGET_FILE:gravcomp-eval>"
                                                            GRAVCOMP_ENVELOPE_EXE="$<TARGET_FILE:gravcomp-envelope>")
endif()

# --- cross-check against Orocos KDL (optional) ---------------------------------------------------
include(${PROJECT_SOURCE_DIR}/cmake/GravcompKDL.cmake)
if(TARGET gravcomp_kdl)
  gravcomp_add_test(urdf_kdl_crosscheck_test SOURCES kdl_crosscheck_test.cpp LIBS gravcomp::gravcomp gravcomp::urdf gravcomp_kdl)
endif()
