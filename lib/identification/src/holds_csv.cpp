#include "gravcomp/identification/holds_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "gravcomp/text.hpp"

namespace gravcomp::identification {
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

// The header's faults, in the order a reader meets them: a duplicate column, and with a chain a
// q_ or tau_ column it has no joint for (column by column), then a chain joint without its
// columns; last a missing f_ column. Without a chain, only what needs none.
void checkColumns(const std::vector<std::string>& names, const Chain<double, Dynamic>* chain, const Failure& fail) {
  std::set<std::string> used;
  for (const std::string& name : names) {
    if (!used.insert(name).second && !name.empty()) fail("column '" + printable(name) + "' appears twice");
    if (name == "f_x" || name == "f_y" || name == "f_z") continue;
    const bool is_q = name.rfind("q_", 0) == 0, is_tau = name.rfind("tau_", 0) == 0;
    if ((!is_q && !is_tau) || !chain) continue;  // other columns are ignored
    const std::string joint = name.substr(is_q ? 2 : 4);
    const auto& joints = chain->jointNames();
    if (std::find(joints.begin(), joints.end(), joint) != joints.end()) continue;
    const int folded = chain->foldedIndex(joint);
    if (is_q && folded >= 0 && !chain->foldedIsMimic(folded)) continue;
    std::string known;
    for (const std::string& j : joints) known += (known.empty() ? "" : ", ") + printable(j);
    fail("column '" + printable(name) + "' names no " + std::string(is_q ? "joint of the chain or folded joint" : "joint of the chain") +
         " (chain joints: " + known + ")");
  }
  if (chain)
    for (const std::string& joint : chain->jointNames()) {
      if (!used.count("q_" + joint)) fail("no column q_" + printable(joint));
      if (!used.count("tau_" + joint)) fail("no column tau_" + printable(joint));
    }
  for (const char* axis : {"f_x", "f_y", "f_z"})
    if (!used.count(axis)) fail(std::string("no column ") + axis);
}

// Where each of the table's values is in a row: the q_ and tau_ columns of each joint, each extra
// q_ column, f_x, f_y, f_z. The joints in header order, or with a chain (whose columns passed
// checkColumns()) in its order, so that a row's faults are met in the order a chain's reader meets them.
struct Layout {
  std::vector<int> q, tau, extra_q;
  int force[3] = {-1, -1, -1};
};

Layout layoutOf(const std::vector<std::string>& names, const Chain<double, Dynamic>* chain, HoldsTable& table) {
  Layout layout;
  const auto column = [&](const std::string& name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  if (chain)
    for (const std::string& joint : chain->jointNames()) {
      table.joint_names.push_back(joint);
      layout.q.push_back(column("q_" + joint));
      layout.tau.push_back(column("tau_" + joint));
    }
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c].rfind("q_", 0) != 0) continue;
    const std::string joint = names[c].substr(2);
    const int tau = column("tau_" + joint);
    if (chain && std::find(table.joint_names.begin(), table.joint_names.end(), joint) != table.joint_names.end()) continue;
    if (tau < static_cast<int>(names.size())) {
      table.joint_names.push_back(joint);
      layout.q.push_back(static_cast<int>(c));
      layout.tau.push_back(tau);
    } else {
      table.extra_q_names.push_back(joint);
      layout.extra_q.push_back(static_cast<int>(c));
    }
  }
  for (int a = 0; a < 3; ++a) layout.force[a] = column(std::string("f_") + char('x' + a));
  return layout;
}

// What a hold can be: joints within their limits but for a margin (1 rad, 0.2 m; 1000 rad or
// 100 m where there are none).
void checkPosition(const Chain<double, Dynamic>& chain, int i, double q, int line, const Failure& fail) {
  const bool revolute = chain.jointType(i) == JointType::Revolute;
  const double margin = revolute ? 1.0 : 0.2, unlimited = revolute ? 1000.0 : 100.0;
  const double lo = std::isfinite(chain.lowerLimits()[i]) ? chain.lowerLimits()[i] - margin : -unlimited;
  const double hi = std::isfinite(chain.upperLimits()[i]) ? chain.upperLimits()[i] + margin : unlimited;
  if (q < lo || q > hi)
    fail("line " + std::to_string(line) + ": q_" + printable(chain.jointNames()[static_cast<std::size_t>(i)]) + " = " + shortNumber(q) +
         " is far outside the joint's range (" + shortNumber(lo) + " to " + shortNumber(hi) + " with the margin)");
}

// A torque no actuator gives: 1e7 N m or N.
constexpr double kLargestTorque = 1e7;

// A static hold feels about 1 g, a vehicle's a little more or less; nothing holds still at 3 g.
constexpr double kLeastStaticG = 0.2, kMostStaticG = 3.0;

// The numbers of one row (line `number`), each checked, appended to `values` in the table's
// order: q and tau of each joint, f_x, f_y, f_z, the extra q.
void parseRow(const std::vector<std::string>& row, const std::vector<std::string>& names, const Layout& layout,
              const HoldsTable& table, const Chain<double, Dynamic>* chain, int number, const Failure& fail, std::vector<double>& values) {
  const auto value = [&](int column) {
    double v = 0.0;
    if (!finiteNumber(row[static_cast<std::size_t>(column)], v))
      fail("line " + std::to_string(number) + ", column '" + printable(names[static_cast<std::size_t>(column)]) + "': '" +
           printable(row[static_cast<std::size_t>(column)].substr(0, 40)) + "' is not a finite number");
    values.push_back(v);
    return v;
  };
  for (std::size_t k = 0; k < layout.q.size(); ++k) {
    const double q = value(layout.q[k]);
    const double tau = value(layout.tau[k]);
    if (chain) checkPosition(*chain, static_cast<int>(k), q, number, fail);
    if (std::abs(tau) > kLargestTorque)
      fail("line " + std::to_string(number) + ": tau_" + printable(table.joint_names[k]) + " = " + shortNumber(tau) +
           " is beyond any actuator (1e7 N m or N)");
  }
  Eigen::Vector3d f;
  for (int a = 0; a < 3; ++a) f[a] = value(layout.force[a]);
  const double magnitude = f.norm();
  if (magnitude < kLeastStaticG * kStandardGravity || magnitude > kMostStaticG * kStandardGravity)
    fail("line " + std::to_string(number) + ": the accelerometer read |f| = " + shortNumber(magnitude) +
         " m/s^2, which is no static hold (expected about 9.81)");
  for (const int column : layout.extra_q) value(column);
}

// The values of each row, in parseRow()'s order, into the table's matrices.
void fillMatrices(const std::vector<double>& values, HoldsTable& table) {
  const Eigen::Index rows = static_cast<Eigen::Index>(table.lines.size());
  const Eigen::Index n = static_cast<Eigen::Index>(table.joint_names.size());
  const Eigen::Index extra = static_cast<Eigen::Index>(table.extra_q_names.size());
  const Eigen::Index width = 2 * n + 3 + extra;
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> all(values.data(), rows, width);
  table.q.resize(rows, n);
  table.tau.resize(rows, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    table.q.col(k) = all.col(2 * k);
    table.tau.col(k) = all.col(2 * k + 1);
  }
  table.f = all.middleCols(2 * n, 3);
  table.extra_q = all.rightCols(extra);
}

// The table of the text in `in`, named `source` in messages. With a chain, its columns and each
// row's joint positions are checked against it as they are read, so that a file's first fault is
// the one a chain's reader meets first.
HoldsTable readTable(std::istream& in, const std::string& source, const Chain<double, Dynamic>* chain) {
  const Failure fail{source};
  std::string header;
  LineFault fault = LineFault::None;
  if (!readLine(in, header, fault)) fail("is empty (it needs a header row and one row per hold)");
  checkLine(fault, "the header", fail);
  if (header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);  // a UTF-8 byte order mark
  HoldsTable table;
  table.source = source;
  table.columns = fields(header);
  const std::vector<std::string>& names = table.columns;
  checkColumns(names, chain, fail);
  const Layout layout = layoutOf(names, chain, table);

  // The optional pair and side columns, both or neither.
  const auto find = [&](const char* name) { return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin()); };
  const int pair_column = find("pair"), side_column = find("side");
  const bool paired = pair_column < static_cast<int>(names.size()) && side_column < static_cast<int>(names.size());
  const auto whole = [&](const std::string& text, int number, const char* name, double low, double high) {
    double v = 0.0;
    if (!finiteNumber(text, v) || v != std::floor(v) || v < low || v > high)
      fail("line " + std::to_string(number) + ", column '" + name + "': '" + printable(text.substr(0, 40)) + "' is not " +
           (std::string(name) == "side" ? "-1, 0 or 1" : "a whole number from -1"));
    return v;
  };

  std::vector<double> values;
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
    parseRow(row, names, layout, table, chain, number, fail, values);
    if (paired) {
      table.pair.push_back(static_cast<long>(whole(row[static_cast<std::size_t>(pair_column)], number, "pair", -1, 1e15)));
      table.side.push_back(static_cast<int>(whole(row[static_cast<std::size_t>(side_column)], number, "side", -1, 1)));
    }
    table.lines.push_back(number);
  }
  if (table.lines.empty()) fail("has no row of holds after its header");
  fillMatrices(values, table);
  return table;
}

HoldsTable readTableFile(const std::string& path, const Chain<double, Dynamic>* chain) {
  std::ifstream in;
  try {
    in = openTextFile(path, "holds file");
  } catch (const Error& e) {  // the core's plain Error, as this file's type
    throw HoldsError(e.what());
  }
  return readTable(in, path, chain);
}

// The index of `name` in `names` (present: checkColumns() passed).
Eigen::Index indexOf(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<Eigen::Index>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

HoldsTable readHoldsTable(const std::string& path) { return readTableFile(path, nullptr); }

HoldsTable readHoldsTableText(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return readTable(in, source, nullptr);
}

std::vector<Hold> holdsForChain(const HoldsTable& table, const Chain<double, Dynamic>& chain) {
  const Failure fail{table.source};
  const Eigen::Index rows = static_cast<Eigen::Index>(table.lines.size());
  const auto joints = static_cast<Eigen::Index>(table.joint_names.size()), extra = static_cast<Eigen::Index>(table.extra_q_names.size());
  if (table.q.rows() != rows || table.q.cols() != joints || table.tau.rows() != rows || table.tau.cols() != joints ||
      table.extra_q.rows() != rows || table.extra_q.cols() != extra || table.f.rows() != rows || table.f.cols() != 3)
    fail("the table's matrices do not match its names and lines");
  checkColumns(table.columns, &chain, fail);
  const int n = chain.size();
  std::vector<Eigen::Index> column(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) column[static_cast<std::size_t>(i)] = indexOf(table.joint_names, chain.jointNames()[static_cast<std::size_t>(i)]);
  std::vector<Hold> holds(static_cast<std::size_t>(rows));
  for (Eigen::Index r = 0; r < rows; ++r) {
    Hold& hold = holds[static_cast<std::size_t>(r)];
    hold.q.resize(n);
    hold.tau.resize(n);
    for (int i = 0; i < n; ++i) {
      hold.q[i] = table.q(r, column[static_cast<std::size_t>(i)]);
      hold.tau[i] = table.tau(r, column[static_cast<std::size_t>(i)]);
      checkPosition(chain, i, hold.q[i], table.lines[static_cast<std::size_t>(r)], fail);
    }
    hold.specific_force = table.f.row(r).transpose();
    if (!table.pair.empty()) {
      hold.pair = table.pair[static_cast<std::size_t>(r)];
      hold.side = table.side[static_cast<std::size_t>(r)];
    }
    for (Eigen::Index e = 0; e < extra; ++e) hold.folded.emplace_back(chain.foldedIndex(table.extra_q_names[static_cast<std::size_t>(e)]), table.extra_q(r, e));
  }
  return holds;
}

std::vector<Hold> readHolds(const std::string& path, const Chain<double, Dynamic>& chain) {
  return holdsForChain(readTableFile(path, &chain), chain);
}

}  // namespace gravcomp::identification
