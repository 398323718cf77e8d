#pragma once
// --rt for the plant and the controller: the real-time hygiene a 1 kHz loop wants on Linux —
// SCHED_FIFO, memory locked so no page fault lands in a tick, and optionally one CPU of its own.
// Each step that the system does not permit is said in one line, and the program goes on without
// it (as a robot's process would rather run late than not at all).

#include <string>
#include <vector>

#include "command_line.hpp"

namespace gravcomp::cli {

struct RealtimeRequest {
  bool enabled = false;
  int priority = 80;  ///< SCHED_FIFO, 1..99
  int cpu = -1;       ///< pin to this CPU; -1: leave the affinity alone
};

/// The options "rt" (a flag), "rt-priority" and "rt-cpu" of `options`.
RealtimeRequest realtimeRequest(const CommandLine& options);
/// The option names, for parseOptions().
inline const std::vector<std::string> kRealtimeOptions = {"rt", "rt-priority", "rt-cpu"};
/// Applies it; one line per step saying what took effect or why not ("" when not enabled).
std::string enableRealtime(const RealtimeRequest& request);

}  // namespace gravcomp::cli
