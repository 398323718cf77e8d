#pragma once
// A message as gravcomp-log csv's columns: Flatten turns visit()'s fields (messages.hpp) into one
// call per column, so that the CSV header, the CSV rows and the in-memory columns (log_columns.hpp)
// are one walk with different sinks.

#include <cstdint>
#include <string>
#include <vector>

namespace gravcomp::logs {

/// A column's name in parts, joined only when asked: field, field_<suffix> (a vector's x, y, z)
/// or field_<index> (a joint array's entry).
struct ColumnName {
  const char* field;
  const char* suffix = nullptr;
  int index = -1;
  std::string text() const;
};

enum class CellKind { Integer, Real, Text };

/// One column of a channel: the values of every event, in the vector of its kind. A joint array's
/// entry past an event's num_joints is NaN (Real), a missing joint name "" (Text).
struct Column {
  std::string name;
  CellKind kind = CellKind::Real;
  std::vector<std::int64_t> integers;
  std::vector<double> reals;
  std::vector<std::string> texts;
};

/// A visitor of visit() that calls, once per column in order,
///   sink.integer(const ColumnName&, std::int64_t)
///   sink.real(const ColumnName&, double)
///   sink.text(const ColumnName&, const std::string&)
///   sink.absent(const ColumnName&, CellKind)   a joint array's entry past the event's joints
/// with `width` columns per joint array (the widest over the channel).
template <class Sink>
struct Flatten {
  Sink& sink;
  int width;

  void integer(const char* name, std::int64_t v) { sink.integer(ColumnName{name}, v); }
  void count(const char* name, std::int32_t v) { sink.integer(ColumnName{name}, v); }
  void real(const char* name, double x) { sink.real(ColumnName{name}, x); }
  void vec(const char* name, const double* v, int n, const char* const* suffix) {
    for (int i = 0; i < n; ++i) sink.real(ColumnName{name, suffix[i]}, v[i]);
  }
  void joints(const char* name, const double* v, std::int32_t used) {
    for (int i = 0; i < width; ++i) {
      if (i < used)
        sink.real(ColumnName{name, nullptr, i}, v[i]);
      else
        sink.absent(ColumnName{name, nullptr, i}, CellKind::Real);
    }
  }
  void text(const char* name, const std::string& s) { sink.text(ColumnName{name}, s); }
  void texts(const char* name, const std::vector<std::string>& v) {
    for (int i = 0; i < width; ++i) {
      if (i < static_cast<int>(v.size()))
        sink.text(ColumnName{name, nullptr, i}, v[static_cast<std::size_t>(i)]);
      else
        sink.absent(ColumnName{name, nullptr, i}, CellKind::Text);
    }
  }
};

}  // namespace gravcomp::logs
