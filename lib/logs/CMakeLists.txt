# LCM logs of the apps (LCM, the generated types and the core): the reader with its framing
# checks, the messages field by field, the known channels' columns, and the static holds.
gravcomp_add_component(logs
  SOURCES
    src/holds.cpp
    src/known_channels.cpp
    src/log_columns.cpp
    src/log_reader.cpp
    src/log_scan.cpp
    src/message_columns.cpp
    src/messages.cpp
    src/older_versions.cpp
  PUBLIC gravcomp gravcomp::lcmtypes)
# The older versions of the types (lcmtypes/legacy) are this library's own business.
add_dependencies(gravcomp_logs gravcomp_lcmtypes_legacy_cpp)
target_include_directories(gravcomp_logs PRIVATE $<BUILD_INTERFACE:${GRAVCOMP_LCM_LEGACY_INCLUDE_DIR}>)
