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
  PUBLIC gravcomp gravcomp::lcmtypes)
