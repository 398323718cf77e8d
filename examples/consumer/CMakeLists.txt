# A project of your own that links an installed libgravcomp:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/gravcomp/is/installed
cmake_minimum_required(VERSION 3.16)
project(gravcomp_consumer LANGUAGES CXX)

find_package(gravcomp 0.1 CONFIG REQUIRED COMPONENTS ${GRAVCOMP_COMPONENTS})  # e.g. urdf simbody

add_executable(hold_raven hold_raven.cpp)           # the core alone: Eigen, nothing else
target_link_libraries(hold_raven PRIVATE gravcomp::gravcomp)
if(TARGET gravcomp::identification)                 # installed unless left out (install components)
  add_executable(calibrate_online calibrate_online.cpp)  # identification: Eigen only too
  target_link_libraries(calibrate_online PRIVATE gravcomp::identification)
endif()

if(TARGET gravcomp::urdf)                           # installed when urdfdom was there
  add_executable(hold_urdf hold_urdf.cpp)           # plus the URDF loader
  target_link_libraries(hold_urdf PRIVATE gravcomp::urdf)
  # The control law is all gravcomp::control (Eigen only); the loader just reads the arm's URDF.
  add_executable(control_loop control_loop.cpp)
  target_link_libraries(control_loop PRIVATE gravcomp::control gravcomp::urdf)
endif()

if(TARGET gravcomp::simbody)                        # installed when Simbody was there
  add_executable(check_on_simbody check_on_simbody.cpp)   # plus the Simbody validation harness
  target_link_libraries(check_on_simbody PRIVATE gravcomp::simbody gravcomp::urdf)
endif()
