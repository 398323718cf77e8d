#include "gravcomp/logs/log_columns.hpp"

#include <cerrno>
#include <cstring>

#include "gravcomp/logs/known_channels.hpp"
#include "gravcomp/logs/log_reader.hpp"
#include "gravcomp/logs/log_scan.hpp"
#include "gravcomp/text.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp::logs {
namespace {

constexpr std::size_t kTimeColumns = 2;  // t, timestamp

Column timeColumn(const char* name, CellKind kind) {
  Column c;
  c.name = name;
  c.kind = kind;
  return c;
}

// The tables of the channels the scan found a well-formed event on, without rows.
std::map<std::string, ChannelColumns> emptyTables(const LogScan& scan) {
  std::map<std::string, ChannelColumns> tables;
  const auto& channels = knownChannels();
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const ChannelStats& st = scan.stats[k];
    if (st.events == st.malformed) continue;
    ChannelColumns& table = tables[channels[k]->name()];
    table.type = channels[k]->typeName();
    table.columns = {timeColumn("t", CellKind::Real), timeColumn("timestamp", CellKind::Integer)};
    for (Column& c : channels[k]->emptyColumns(st.max_joints)) table.columns.push_back(std::move(c));
  }
  return tables;
}

}  // namespace

LogColumns readLogColumns(const std::string& path) {
  LogScan scan;
  if (!scanLog(path, scan)) throw Error("cannot open the log '" + printable(path, 200) + "': " + std::strerror(errno));
  LogColumns out;
  out.channels = emptyTables(scan);
  const auto& channels = knownChannels();
  LogReader reader(path);
  LogReader::Event ev;
  std::vector<std::string> ignored;  // the scan's problems already
  std::string ignored_end;
  while (reader.ok() && reader.next(ev, ignored, ignored_end)) {
    const int k = knownChannelIndex(ev.e->channel);
    if (k < 0) continue;
    const KnownChannel& channel = *channels[static_cast<std::size_t>(k)];
    int joints = 0;
    if (!channel.check(ev.e->data, ev.e->datalen, joints).empty()) continue;
    ChannelColumns& table = out.channels.at(channel.name());
    const int width = scan.stats[static_cast<std::size_t>(k)].max_joints;
    if (!channel.appendRow(table.columns, kTimeColumns, ev.e->data, ev.e->datalen, width)) continue;
    table.columns[0].reals.push_back(static_cast<double>(ev.e->timestamp - scan.first_timestamp) * 1e-6);
    table.columns[1].integers.push_back(ev.e->timestamp);
    ++table.rows;
  }
  out.problems = std::move(scan.problems);
  out.truncated_end = std::move(scan.truncated_end);
  out.unknown = std::move(scan.unknown);
  out.events = scan.events;
  return out;
}

}  // namespace gravcomp::logs
