#pragma once
// The least-squares problem of an identification, accumulated: A = sum Y^T Y, b = sum Y^T tau,
// c = sum tau^T tau over the joint rows of every hold, kept apart for level and tilted holds.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/identification/result.hpp"

namespace gravcomp::identification {

struct NormalEquations {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  double c = 0.0;
  int holds = 0;
  int rows = 0;  ///< joint rows: holds x n
};

/// What the solver needs to know about the chain besides the data.
struct ProblemDescription {
  int links = 0;
  std::vector<std::string> link_names, joint_names;
  Eigen::VectorXd nominal;     ///< 5n, offsets zero
  double length_scale = 1.0;   ///< m
  double gravity = 9.81;       ///< m/s^2: offsets are compared as offset / (gravity * ...)
};

/// Solves for the identified combinations, holding the others at nominal (the smallest change in
/// the length-scaled parameters) and every mass at zero or above. May allocate.
Result solve(const NormalEquations& level, const NormalEquations& tilted, const ProblemDescription& problem,
             const Settings& settings);

/// The parameter names solve() reports: "LINK.m", "LINK.mcx", ... then "JOINT.offset".
std::vector<std::string> parameterNames(const ProblemDescription& problem);

}  // namespace gravcomp::identification
