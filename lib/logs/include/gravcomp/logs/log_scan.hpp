#pragma once
// One pass over a log: every event on a known channel checked, the counts and problems that
// gravcomp-log check reports, and each channel's widest joint array (its CSV columns).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gravcomp::logs {

struct ChannelStats {
  std::int64_t events = 0;
  std::int64_t malformed = 0;
  int max_joints = 0;  ///< over its well-formed events
};

struct LogScan {
  std::vector<ChannelStats> stats;              ///< one per knownChannels() entry, in its order
  std::map<std::string, std::int64_t> unknown;  ///< events on other channels, by channel
  std::vector<std::string> problems;            ///< malformed events and framing faults, in file order
  std::string truncated_end;                    ///< a partial last event: a warning, not a problem
  std::int64_t events = 0;
  std::int64_t malformed = 0;                   ///< problems.size()
  std::int64_t first_timestamp = 0;             ///< the first event's receive time, us
};

/// Reads the log at `path` once (LogReader) and checks every event on a known channel. False when
/// the file cannot be opened (errno says why). Throws nothing but bad_alloc.
bool scanLog(const std::string& path, LogScan& scan);

}  // namespace gravcomp::logs
