// gravcomp-log holds: the static holds in a log, as gravcomp-identify's holds file.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gravcomp::logtools {

struct HoldOptions {
  double max_velocity = 0.01;   ///< rad/s or m/s: every joint slower than this is still
  double max_rate = 0.005;      ///< rad/s: the base's gyro below this (when the log has a gyro)
  double min_duration = 0.5;    ///< s of a still stretch kept (after the trims) for it to count as a hold
  double settle = 0.5;          ///< s dropped at the start of every stretch: the arm settling
  double trim_end = 0.1;        ///< s dropped at its end: a move starts before the joints are fast
  std::vector<std::string> joint_names;  ///< empty: from GRAVCOMP_DESCRIPTION
  /// --torque command: the controller's commands (GRAVCOMP_COMMAND) answering the stretch's states,
  /// instead of the joint state's torque (what the actuators applied, the default).
  bool command_torque = false;
};

/// Parses "holds LOGFILE [options]"; throws std::invalid_argument with a one-line message.
HoldOptions parseHoldOptions(const std::vector<std::string>& args, std::string& log_path);

/// Writes the holds file to `out`, a summary to `err`. Exit status: 0 holds written, 1 no hold or
/// malformed events skipped, 2 an unreadable log or no joint names.
int extractHolds(const std::string& log_path, const HoldOptions& options, std::FILE* out, std::FILE* err);

}  // namespace gravcomp::logtools
