#include "gravcomp/identification/static_friction.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace gravcomp::identification {

namespace {
// The half differences of `torque`'s rows, pair by pair: the first row from below less the first
// from above (rows of pair -1 or side 0 are in no pair).
StaticFriction halfDifferences(const std::vector<long>& pairs, const std::vector<int>& sides, const Eigen::MatrixXd& torque) {
  std::map<long, std::pair<long, long>> rows_of;  // pair -> its row from below, its row from above
  for (std::size_t r = 0; r < pairs.size(); ++r) {
    if (pairs[r] < 0 || sides[r] == 0) continue;
    auto& rows = rows_of.try_emplace(pairs[r], -1, -1).first->second;
    long& slot = sides[r] < 0 ? rows.first : rows.second;
    if (slot < 0) slot = static_cast<long>(r);
  }
  std::vector<Eigen::VectorXd> halves;  // one per complete pair
  for (const auto& [pair, rows] : rows_of)
    if (rows.first >= 0 && rows.second >= 0) halves.push_back(0.5 * (torque.row(rows.first) - torque.row(rows.second)).transpose());
  if (halves.empty()) throw HoldsError("no pair of holds approached from both sides: static friction needs --target identify's holds");
  const Eigen::Index n = torque.cols();
  StaticFriction out;
  out.pairs = static_cast<int>(halves.size());
  out.friction = Eigen::VectorXd::Zero(n);
  for (const Eigen::VectorXd& h : halves) out.friction += h / static_cast<double>(halves.size());
  out.sigma = Eigen::VectorXd::Constant(n, NAN);
  if (halves.size() > 1) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
    for (const Eigen::VectorXd& h : halves) sum += (h - out.friction).cwiseAbs2();
    out.sigma = (sum / static_cast<double>(halves.size() - 1)).cwiseSqrt();
  }
  return out;
}

// Every table's pairs and sides in turn, each table's pairs numbered after the last one's (a pair
// belongs to its file). Throws HoldsError for a table without the columns.
void stackedPairs(const std::vector<HoldsTable>& tables, std::vector<long>& pairs, std::vector<int>& sides) {
  long first_pair = 0;
  for (const HoldsTable& table : tables) {
    if (table.pair.size() != table.lines.size())
      throw HoldsError(table.source + ": no pair and side columns (gravcomp-log holds writes them for --target identify's holds)");
    long last = -1;
    for (std::size_t r = 0; r < table.pair.size(); ++r) {
      pairs.push_back(table.pair[r] < 0 ? -1 : first_pair + table.pair[r]);
      sides.push_back(table.side[r]);
      last = std::max(last, table.pair[r]);
    }
    first_pair += last + 1;
  }
}

// Every table's torques in turn, in joint_names' order (a table without one of them is an error).
Eigen::MatrixXd stackedTorques(const std::vector<HoldsTable>& tables, const std::vector<std::string>& joint_names) {
  Eigen::Index rows = 0;
  for (const HoldsTable& table : tables) rows += static_cast<Eigen::Index>(table.lines.size());
  Eigen::MatrixXd torque(rows, static_cast<Eigen::Index>(joint_names.size()));
  Eigen::Index first_row = 0;
  for (const HoldsTable& table : tables) {
    for (std::size_t j = 0; j < joint_names.size(); ++j) {
      const auto found = std::find(table.joint_names.begin(), table.joint_names.end(), joint_names[j]);
      if (found == table.joint_names.end()) throw HoldsError(table.source + ": no tau_" + joint_names[j] + " column");
      torque.block(first_row, static_cast<Eigen::Index>(j), table.tau.rows(), 1) = table.tau.col(found - table.joint_names.begin());
    }
    first_row += table.tau.rows();
  }
  return torque;
}
}  // namespace

StaticFriction estimateStaticFriction(const std::vector<HoldsTable>& tables, const std::vector<std::string>& joint_names) {
  std::vector<long> pairs;
  std::vector<int> sides;
  stackedPairs(tables, pairs, sides);
  return halfDifferences(pairs, sides, stackedTorques(tables, joint_names));
}

StaticFriction estimateStaticFriction(const std::vector<HoldsTable>& tables, const std::vector<std::string>& joint_names,
                                      const Eigen::MatrixXd& residuals) {
  std::vector<long> pairs;
  std::vector<int> sides;
  stackedPairs(tables, pairs, sides);
  const auto rows = static_cast<Eigen::Index>(pairs.size());
  if (residuals.rows() != rows || residuals.cols() != static_cast<Eigen::Index>(joint_names.size()))
    throw HoldsError("static friction: " + std::to_string(residuals.rows()) + " x " + std::to_string(residuals.cols()) + " residuals for " +
                     std::to_string(rows) + " holds of " + std::to_string(joint_names.size()) + " joints");
  return halfDifferences(pairs, sides, residuals);
}

StaticFriction estimateStaticFriction(const std::vector<Hold>& holds, const Eigen::MatrixXd& residuals) {
  if (residuals.rows() != static_cast<Eigen::Index>(holds.size()))
    throw HoldsError("static friction: " + std::to_string(residuals.rows()) + " residuals for " + std::to_string(holds.size()) + " holds");
  std::vector<long> pairs;
  std::vector<int> sides;
  for (const Hold& h : holds) {
    pairs.push_back(h.pair);
    sides.push_back(h.side);
  }
  return halfDifferences(pairs, sides, residuals);
}

}  // namespace gravcomp::identification
