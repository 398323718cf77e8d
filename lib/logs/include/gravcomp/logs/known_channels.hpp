#pragma once
// The channels of the gravcomp apps (<gravcomp_lcm/channels.hpp>), each with its message type:
// checking an event, and its columns as gravcomp-log csv writes them and log_columns.hpp keeps them.

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "gravcomp/logs/message_columns.hpp"

namespace gravcomp::logs {

class KnownChannel {
 public:
  explicit KnownChannel(const char* name) : name_(name) {}
  virtual ~KnownChannel() = default;
  const char* name() const { return name_; }
  /// The lcmt_* type the channel carries.
  virtual const char* typeName() const = 0;
  /// "" when the event decodes exactly and is sane (num_joints within 0..MAX_JOINTS, every real
  /// finite), `joints` set to its num_joints then; else why not. Throws nothing but bad_alloc.
  virtual std::string check(const void* data, int size, int& joints) const = 0;
  /// gravcomp-log csv's header after its "t": ",name,..." with `width` columns per joint array.
  virtual void csvHeader(std::ostream& out, int width) const = 0;
  /// One event's fields after its t: ",value,..."; nothing when it does not decode.
  virtual void csvRow(std::ostream& out, const void* data, int size, int width) const = 0;
  /// The csvHeader()'s columns, named and typed, without values.
  virtual std::vector<Column> emptyColumns(int width) const = 0;
  /// Appends one event to columns[first..], which emptyColumns(width) made; false (nothing
  /// appended) when it does not decode.
  virtual bool appendRow(std::vector<Column>& columns, std::size_t first, const void* data, int size, int width) const = 0;

 private:
  const char* name_;
};

/// Every known channel, in gravcomp-log check's order.
const std::vector<std::unique_ptr<KnownChannel>>& knownChannels();

/// The index of `channel` in knownChannels(), or -1.
int knownChannelIndex(const char* channel);

}  // namespace gravcomp::logs
