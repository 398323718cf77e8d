# The control law: the core plus the controller's safeguards (Eigen only, no messaging).
gravcomp_add_component(control
  SOURCES
    src/controller.cpp
    src/elastic_joints.cpp
    src/payload_estimator.cpp
    src/payload_term.cpp
    src/link_accelerometers.cpp
    src/flags.cpp
    src/mode.cpp
    src/raven_gains.cpp
    src/run_clock.cpp
    src/run_metrics.cpp
    src/sensor_estimators.cpp
    src/targets.cpp
  PUBLIC gravcomp)
