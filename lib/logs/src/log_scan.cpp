#include "gravcomp/logs/log_scan.hpp"

#include <algorithm>

#include "gravcomp/logs/known_channels.hpp"
#include "gravcomp/logs/log_reader.hpp"

namespace gravcomp::logs {

bool scanLog(const std::string& path, LogScan& s) {
  LogReader reader(path);
  if (!reader.ok()) return false;
  const auto& channels = knownChannels();
  s.stats.assign(channels.size(), ChannelStats{});
  LogReader::Event ev;
  while (reader.next(ev, s.problems, s.truncated_end)) {
    if (s.events == 0) s.first_timestamp = ev.e->timestamp;
    ++s.events;
    const int k = knownChannelIndex(ev.e->channel);
    if (k < 0) {
      ++s.unknown[ev.e->channel];
      continue;
    }
    ChannelStats& st = s.stats[static_cast<std::size_t>(k)];
    ++st.events;
    int joints = 0;
    const std::string why = channels[static_cast<std::size_t>(k)]->check(ev.e->data, ev.e->datalen, joints);
    if (!why.empty()) {
      ++st.malformed;
      s.problems.push_back("event " + std::to_string(ev.e->eventnum) + " on " + ev.e->channel + ": " + why);
    } else {
      st.max_joints = std::max(st.max_joints, joints);
    }
  }
  s.malformed = static_cast<std::int64_t>(s.problems.size());
  return true;
}

}  // namespace gravcomp::logs
