#pragma once
// The least-squares problem of an identification, accumulated over the joint rows y (1 x 5n, the
// regressor row and the offset's unit entry) and torques tau of every hold, kept apart for level
// and tilted holds. MassIdentifier keeps it as an orthogonal factor (LeastSquaresFactor): the rows
// are rotated into a square R, so the rank and the fit do not depend on how often a hold repeats.
// Normal equations (A = sum y^T y) square the condition number, and their rounding grows with the
// count: a million copies of one hold read as rank 5 where one pose shows at most n.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/identification/result.hpp"

namespace gravcomp::identification {

/// For every parameter vector theta, sum over the rows of (y theta - tau)^2 equals
/// |r theta - z|^2 + residual_square. Any r with that property will do (r^T r = sum y^T y); the
/// identifier's is upper triangular.
struct LeastSquaresFactor {
  Eigen::MatrixXd r;           ///< 5n columns (a row count of its own)
  Eigen::VectorXd z;           ///< as many entries as r has rows
  double residual_square = 0.0;  ///< (N m)^2: what no parameter can explain
  int holds = 0;
  int rows = 0;  ///< joint rows: holds x n
};

/// Folds one row y (5n entries; overwritten) with its torque tau into an upper-triangular r
/// (5n x 5n), z and residual_square by Givens rotations. noexcept and allocation-free: the
/// identifier's per-hold work. Exact zeros in y (the regressor is block triangular) are skipped.
template <typename RMatrix, typename ZVector, typename Row>
void foldRow(RMatrix& r, ZVector& z, double& residual_square, Row& y, double tau) noexcept {
  const Eigen::Index p = y.size();
  for (Eigen::Index k = 0; k < p; ++k) {
    const double x = y[k];
    if (x == 0.0) continue;
    const double diagonal = r(k, k);
    // Entries stay below 1e100 times the square root of the row count, so the squares are finite.
    const double h = std::sqrt(diagonal * diagonal + x * x);
    const double c = diagonal / h, s = x / h;
    r(k, k) = h;
    for (Eigen::Index j = k + 1; j < p; ++j) {
      const double upper = r(k, j), lower = y[j];
      r(k, j) = c * upper + s * lower;
      y[j] = c * lower - s * upper;
    }
    const double upper = z[k];
    z[k] = c * upper + s * tau;
    tau = c * tau - s * upper;
  }
  residual_square += tau * tau;
}

/// What the solver needs to know about the chain besides the data.
struct ProblemDescription {
  int links = 0;
  std::vector<std::string> link_names, joint_names;
  Eigen::VectorXd nominal;     ///< 5n, offsets zero
  double length_scale = 1.0;   ///< m
  double gravity = 9.81;       ///< m/s^2: offsets are compared as offset / (gravity * ...)
};

/// Solves for the identified combinations, holding the others at nominal (the smallest change in
/// the length-scaled parameters) and every mass at zero or above. A direction is identified when
/// its singular value exceeds Settings::rank_tolerance of the largest one (or the rounding of
/// rows that many, if that is more). May allocate.
Result solve(const LeastSquaresFactor& level, const LeastSquaresFactor& tilted, const ProblemDescription& problem,
             const Settings& settings);

/// The same problem as sums (the squared form). Its rank can come from rounding once a few
/// hundred thousand rows repeat; MassIdentifier no longer builds it.
struct NormalEquations {
  Eigen::MatrixXd a;  ///< sum y^T y
  Eigen::VectorXd b;  ///< sum y^T tau
  double c = 0.0;     ///< sum tau^2
  int holds = 0;
  int rows = 0;  ///< joint rows: holds x n
};

/// The same from sums: factored as r = sqrt(Lambda) V^T with A = V Lambda V^T.
[[deprecated("use solve(const LeastSquaresFactor&, ...): normal equations square the condition number")]]
Result solve(const NormalEquations& level, const NormalEquations& tilted, const ProblemDescription& problem,
             const Settings& settings);

/// The parameter names solve() reports: "LINK.m", "LINK.mcx", ... then "JOINT.offset".
std::vector<std::string> parameterNames(const ProblemDescription& problem);

}  // namespace gravcomp::identification
