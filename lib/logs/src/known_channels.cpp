#include "gravcomp/logs/known_channels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <ostream>

#include <gravcomp_lcm/channels.hpp>

#include "gravcomp/logs/messages.hpp"

namespace gravcomp::logs {
namespace {

namespace ch = gravcomp::channels;

// The first problem of a decoded message: a joint count out of range, or a real that is not finite.
struct CheckVisitor {
  std::string problem;
  int numJoints = 0;

  void fail(const std::string& why) {
    if (problem.empty()) problem = why;
  }
  void finite(const std::string& name, double x) {
    if (!std::isfinite(x)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%g", x);
      fail(name + " is " + buf);
    }
  }
  void integer(const char*, std::int64_t) {}
  void count(const char* name, std::int32_t n) {
    if (n < 0 || n > MAX_JOINTS)
      fail(std::string(name) + " = " + std::to_string(n) + " is outside 0.." + std::to_string(MAX_JOINTS));
    else
      numJoints = n;
  }
  void real(const char* name, double x) { finite(name, x); }
  void vec(const char* name, const double* v, int n, const char* const* suffix) {
    for (int i = 0; i < n; ++i) finite(std::string(name) + "_" + suffix[i], v[i]);
  }
  void joints(const char* name, const double* v, std::int32_t n) {
    const int used = std::clamp<std::int32_t>(n, 0, MAX_JOINTS);
    for (int i = 0; i < used; ++i) finite(std::string(name) + "_" + std::to_string(i), v[i]);
  }
  void text(const char*, const std::string&) {}
  void texts(const char*, const std::vector<std::string>&) {}
};

// The CSV header: ",name" per column.
struct CsvHeaderSink {
  std::ostream& out;
  void integer(const ColumnName& c, std::int64_t) { out << ',' << c.text(); }
  void real(const ColumnName& c, double) { out << ',' << c.text(); }
  void text(const ColumnName& c, const std::string&) { out << ',' << c.text(); }
  void absent(const ColumnName& c, CellKind) { out << ',' << c.text(); }
};

// A CSV row: every digit of a real, strings quoted (quotes doubled), an absent entry empty.
struct CsvRowSink {
  std::ostream& out;
  void integer(const ColumnName&, std::int64_t v) { out << ',' << v; }
  void real(const ColumnName&, double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    out << ',' << buf;
  }
  void text(const ColumnName&, const std::string& s) {
    out << ",\"";
    for (char c : s) {
      if (c == '"') out << '"';
      out << c;
    }
    out << '"';
  }
  void absent(const ColumnName&, CellKind) { out << ','; }
};

// The columns, named and typed.
struct LayoutSink {
  std::vector<Column>& columns;
  void add(const ColumnName& c, CellKind kind) {
    Column column;
    column.name = c.text();
    column.kind = kind;
    columns.push_back(std::move(column));
  }
  void integer(const ColumnName& c, std::int64_t) { add(c, CellKind::Integer); }
  void real(const ColumnName& c, double) { add(c, CellKind::Real); }
  void text(const ColumnName& c, const std::string&) { add(c, CellKind::Text); }
  void absent(const ColumnName& c, CellKind kind) { add(c, kind); }
};

// One row appended to the columns LayoutSink made, column by column in the same order.
struct AppendSink {
  std::vector<Column>& columns;
  std::size_t next;
  Column& column() { return columns[next++]; }
  void integer(const ColumnName&, std::int64_t v) { column().integers.push_back(v); }
  void real(const ColumnName&, double x) { column().reals.push_back(x); }
  void text(const ColumnName&, const std::string& s) { column().texts.push_back(s); }
  void absent(const ColumnName&, CellKind kind) {
    Column& c = column();
    if (kind == CellKind::Text)
      c.texts.emplace_back();
    else
      c.reals.push_back(std::numeric_limits<double>::quiet_NaN());
  }
};

template <class T>
class TypedChannel : public KnownChannel {
 public:
  using KnownChannel::KnownChannel;
  const char* typeName() const override { return T::getTypeName(); }

  std::string check(const void* data, int size, int& joints) const override {
    T m;
    std::string why;
    try {
      why = decodeExactly(m, data, size);
    } catch (const std::exception& e) {
      why = std::string("decoding threw: ") + e.what();
    }
    if (!why.empty()) return why;
    CheckVisitor v;
    visit(m, v);
    joints = v.numJoints;
    return v.problem;
  }

  void csvHeader(std::ostream& out, int width) const override {
    CsvHeaderSink sink{out};
    walk(T{}, sink, width);
  }

  void csvRow(std::ostream& out, const void* data, int size, int width) const override {
    T m;
    if (!decodeExactly(m, data, size).empty()) return;
    CsvRowSink sink{out};
    walk(m, sink, width);
  }

  std::vector<Column> emptyColumns(int width) const override {
    std::vector<Column> columns;
    LayoutSink sink{columns};
    walk(T{}, sink, width);
    return columns;
  }

  bool appendRow(std::vector<Column>& columns, std::size_t first, const void* data, int size, int width) const override {
    T m;
    if (!decodeExactly(m, data, size).empty()) return false;
    AppendSink sink{columns, first};
    walk(m, sink, width);
    return true;
  }

 private:
  template <class Sink>
  static void walk(const T& m, Sink& sink, int width) {
    Flatten<Sink> flatten{sink, width};
    visit(m, flatten);
  }
};

std::vector<std::unique_ptr<KnownChannel>> makeChannels() {
  std::vector<std::unique_ptr<KnownChannel>> c;
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_joint_state>>(ch::GRAVCOMP_JOINT_STATE));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_accelerometer>>(ch::GRAVCOMP_ACCEL));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_gyro>>(ch::GRAVCOMP_GYRO));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_torque_command>>(ch::GRAVCOMP_COMMAND));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_controller_status>>(ch::GRAVCOMP_STATUS));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_plant_truth>>(ch::GRAVCOMP_TRUTH));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_robot_description>>(ch::GRAVCOMP_DESCRIPTION));
  return c;
}

}  // namespace

const std::vector<std::unique_ptr<KnownChannel>>& knownChannels() {
  static const std::vector<std::unique_ptr<KnownChannel>> channels = makeChannels();
  return channels;
}

int knownChannelIndex(const char* channel) {
  const auto& channels = knownChannels();
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (std::strcmp(channels[i]->name(), channel) == 0) return static_cast<int>(i);
  return -1;
}

}  // namespace gravcomp::logs
