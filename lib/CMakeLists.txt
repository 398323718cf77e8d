# The library's layers, each a folder with its own include root, each depending only on those
# before it: core (Eigen) <- control (the control law), identification <- urdf (urdfdom) <- simbody (Simbody). A
# layer whose dependency is missing is skipped with one message. logs (LCM logs: the core and the
# LCM types) is added from the top level, after lcmtypes/.
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(identification)
add_subdirectory(testing)  # shared by test/ and bench/, not part of the library
if(urdfdom_FOUND)
  add_subdirectory(urdf)
else()
  message(STATUS "gravcomp: urdfdom not found (liburdfdom-dev): skipping the URDF loader, the Simbody harness "
                 "and everything that reads URDFs")
endif()
if(TARGET gravcomp_urdf)
  find_package(Simbody QUIET)
  if(Simbody_FOUND)
    add_subdirectory(simbody)
  else()
    message(STATUS "gravcomp: Simbody not found (libsimbody-dev): skipping the Simbody harness, "
                   "gravcomp-validate and the plant")
  endif()
endif()
