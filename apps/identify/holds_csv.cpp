#include "holds_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "gravcomp/text.hpp"

namespace gravcomp::identify {
namespace {

constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;

std::string trim(const std::string& text) {
  const std::size_t a = text.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return text.substr(a, text.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// A finite number; values too small for a double (1e-400) are the nearest one, as in the URDF reader.
bool finiteNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  const bool overflow = errno == ERANGE && std::abs(value) > 1.0;
  return end == text.c_str() + text.size() && !overflow && std::isfinite(value);
}

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;

enum class LineFault { None, TooLong, Nul };

// One line (without its end), at most kMaxLineBytes and stopped at a NUL byte (a text file has
// none: /dev/zero ends at its first byte); false at the end of the file.
bool readLine(std::istream& in, std::string& line, LineFault& fault) {
  line.clear();
  fault = LineFault::None;
  for (int c; (c = in.get()) != EOF;) {
    if (c == '\n') return true;
    if (c == '\0' || line.size() >= kMaxLineBytes) {
      fault = c == '\0' ? LineFault::Nul : LineFault::TooLong;
      return true;
    }
    line.push_back(static_cast<char>(c));
  }
  return !line.empty();
}

// Throws the file's HoldsError: one line naming the file.
struct Failure {
  std::string path;
  [[noreturn]] void operator()(const std::string& why) const { throw HoldsError("holds file '" + printable(path) + "': " + why); }
};

// `which` ("the header", "line 7") has no fault, or the file is refused.
void checkLine(LineFault fault, const std::string& which, const Failure& fail) {
  if (fault == LineFault::TooLong) fail(which + " is longer than 1 MiB");
  if (fault == LineFault::Nul) fail(which + " holds a NUL byte: not a text file");
}

// Which column feeds what: q of chain joint i, tau of chain joint i, f axis a, folded joint k.
struct Columns {
  std::vector<int> q, tau;
  int force[3] = {-1, -1, -1};
  std::vector<std::pair<int, int>> folded;  // (column, folded index)
};

Columns mapColumns(const std::vector<std::string>& names, const Chain<double, Dynamic>& chain, const Failure& fail) {
  const int n = chain.size();
  Columns columns;
  columns.q.assign(static_cast<std::size_t>(n), -1);
  columns.tau.assign(static_cast<std::size_t>(n), -1);
  std::map<std::string, int> used;
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string& name = names[c];
    if (used.count(name) && !name.empty()) fail("column '" + printable(name) + "' appears twice");
    used[name] = static_cast<int>(c);
    const int column = static_cast<int>(c);
    if (name == "f_x" || name == "f_y" || name == "f_z") {
      columns.force[name[2] - 'x'] = column;
      continue;
    }
    const bool is_q = name.rfind("q_", 0) == 0, is_tau = name.rfind("tau_", 0) == 0;
    if (!is_q && !is_tau) continue;  // other columns are ignored
    const std::string joint = name.substr(is_q ? 2 : 4);
    int index = -1;
    for (int i = 0; i < n; ++i)
      if (chain.jointNames()[static_cast<std::size_t>(i)] == joint) index = i;
    if (index >= 0) {
      (is_q ? columns.q : columns.tau)[static_cast<std::size_t>(index)] = column;
      continue;
    }
    const int folded = chain.foldedIndex(joint);
    if (is_q && folded >= 0 && !chain.foldedIsMimic(folded)) {
      columns.folded.emplace_back(column, folded);
      continue;
    }
    std::string known;
    for (const std::string& j : chain.jointNames()) known += (known.empty() ? "" : ", ") + printable(j);
    fail("column '" + printable(name) + "' names no " + std::string(is_q ? "joint of the chain or folded joint" : "joint of the chain") +
         " (chain joints: " + known + ")");
  }
  for (int i = 0; i < n; ++i) {
    const std::string& joint = chain.jointNames()[static_cast<std::size_t>(i)];
    if (columns.q[static_cast<std::size_t>(i)] < 0) fail("no column q_" + printable(joint));
    if (columns.tau[static_cast<std::size_t>(i)] < 0) fail("no column tau_" + printable(joint));
  }
  for (int a = 0; a < 3; ++a)
    if (columns.force[a] < 0) fail(std::string("no column f_") + char('x' + a));
  return columns;
}

// What a hold can be: joints within their limits but for a margin (1 rad, 0.2 m; 1000 rad or
// 100 m where there are none), torques below 1e7 N m or N.
constexpr double kLargestTorque = 1e7;

// A static hold feels about 1 g, a vehicle's a little more or less; nothing holds still at 3 g.
constexpr double kLeastStaticG = 0.2, kMostStaticG = 3.0;

// One row of the file (line `number`) as a hold, each value checked.
identification::Hold parseRow(const std::vector<std::string>& row, const std::vector<std::string>& names, const Columns& columns,
                              const Chain<double, Dynamic>& chain, int number, const Failure& fail) {
  const auto value = [&](int column) {
    double v = 0.0;
    if (!finiteNumber(row[static_cast<std::size_t>(column)], v))
      fail("line " + std::to_string(number) + ", column '" + printable(names[static_cast<std::size_t>(column)]) + "': '" +
           printable(row[static_cast<std::size_t>(column)].substr(0, 40)) + "' is not a finite number");
    return v;
  };
  const int n = chain.size();
  identification::Hold hold;
  hold.q.resize(n);
  hold.tau.resize(n);
  for (int i = 0; i < n; ++i) {
    hold.q[i] = value(columns.q[static_cast<std::size_t>(i)]);
    hold.tau[i] = value(columns.tau[static_cast<std::size_t>(i)]);
    const bool revolute = chain.jointType(i) == JointType::Revolute;
    const double margin = revolute ? 1.0 : 0.2, unlimited = revolute ? 1000.0 : 100.0;
    const double lo = std::isfinite(chain.lowerLimits()[i]) ? chain.lowerLimits()[i] - margin : -unlimited;
    const double hi = std::isfinite(chain.upperLimits()[i]) ? chain.upperLimits()[i] + margin : unlimited;
    const std::string& joint = chain.jointNames()[static_cast<std::size_t>(i)];
    if (hold.q[i] < lo || hold.q[i] > hi)
      fail("line " + std::to_string(number) + ": q_" + printable(joint) + " = " + shortNumber(hold.q[i]) +
           " is far outside the joint's range (" + shortNumber(lo) + " to " + shortNumber(hi) + " with the margin)");
    if (std::abs(hold.tau[i]) > kLargestTorque)
      fail("line " + std::to_string(number) + ": tau_" + printable(joint) + " = " + shortNumber(hold.tau[i]) +
           " is beyond any actuator (1e7 N m or N)");
  }
  for (int a = 0; a < 3; ++a) hold.specific_force[a] = value(columns.force[a]);
  const double magnitude = hold.specific_force.norm();
  if (magnitude < kLeastStaticG * kStandardGravity || magnitude > kMostStaticG * kStandardGravity)
    fail("line " + std::to_string(number) + ": the accelerometer read |f| = " + shortNumber(magnitude) +
         " m/s^2, which is no static hold (expected about 9.81)");
  for (const auto& [column, folded] : columns.folded) hold.folded.emplace_back(folded, value(column));
  return hold;
}

}  // namespace

std::vector<identification::Hold> readHolds(const std::string& path, const Chain<double, Dynamic>& chain) {
  const Failure fail{path};
  std::ifstream in;
  try {
    in = openTextFile(path, "holds file");
  } catch (const Error& e) {  // the core's plain Error, as this file's type
    throw HoldsError(e.what());
  }
  std::string header;
  LineFault fault = LineFault::None;
  if (!readLine(in, header, fault)) fail("is empty (it needs a header row and one row per hold)");
  checkLine(fault, "the header", fail);
  if (header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);  // a UTF-8 byte order mark
  const std::vector<std::string> names = fields(header);
  const Columns columns = mapColumns(names, chain, fail);

  std::vector<identification::Hold> holds;
  std::string line;
  std::size_t bytes = header.size();
  for (int number = 2; readLine(in, line, fault); ++number) {
    checkLine(fault, "line " + std::to_string(number), fail);
    bytes += line.size() + 1;
    if (bytes > kMaxFileBytes) fail("is larger than 1 GiB");
    if (trim(line).empty()) continue;
    const std::vector<std::string> row = fields(line);
    if (row.size() != names.size())
      fail("line " + std::to_string(number) + " has " + std::to_string(row.size()) + " fields, the header " + std::to_string(names.size()));
    holds.push_back(parseRow(row, names, columns, chain, number, fail));
  }
  if (holds.empty()) fail("has no row of holds after its header");
  return holds;
}

}  // namespace gravcomp::identify
