#pragma once
// A whole log in memory, one table per known channel: the columns of gravcomp-log csv (the same
// names, the same events), for programs that analyse a run (the Python package's read_log).

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gravcomp/logs/message_columns.hpp"

namespace gravcomp::logs {

struct ChannelColumns {
  std::string type;             ///< the lcmt_* type the channel carries
  std::size_t rows = 0;         ///< its well-formed events
  /// "t" (Real: s since the log's first event, what the CSV prints with 6 decimals), "timestamp"
  /// (Integer: the event's receive time, us), then gravcomp-log csv's columns after its t.
  std::vector<Column> columns;
};

struct LogColumns {
  std::map<std::string, ChannelColumns> channels;  ///< each known channel with a well-formed event
  std::vector<std::string> problems;               ///< as gravcomp-log check lists them; those events are left out
  std::string truncated_end;                       ///< a partial last event (a logger stopped mid-write), left out
  std::map<std::string, std::int64_t> unknown;     ///< events on other channels, by channel
  std::int64_t events = 0;                         ///< every event read, known or not
};

/// Every event of the log at `path` on a known channel that gravcomp-log check finds well formed,
/// decoded into its channel's columns. Throws gravcomp::Error when the file cannot be opened.
LogColumns readLogColumns(const std::string& path);

}  // namespace gravcomp::logs
