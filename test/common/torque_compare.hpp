#pragma once
// docs/design.md §2's comparison of torque vectors: "agrees to tol relative" means
//   max_i |tau_i - ref_i| <= tol * max(1, max_i |ref_i|)   (N m or N).
// On failure both vectors are printed with round-trip precision (%.17g).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace gravcomp_test {

inline std::string roundTrip(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

template <typename A, typename B>
std::string listValues(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  std::string out;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = static_cast<double>(a.derived().coeff(i));
    const double y = i < b.size() ? static_cast<double>(b.derived().coeff(i)) : std::nan("");
    out += "\n  [" + std::to_string(i) + "] actual " + roundTrip(x) + "  reference " + roundTrip(y) +
           "  diff " + roundTrip(x - y);
  }
  return out;
}

/// The scale docs/design.md §2 uses: max(1, max_i |ref_i|).
template <typename B>
double torqueScale(const Eigen::MatrixBase<B>& reference) {
  double scale = 1.0;
  for (Eigen::Index i = 0; i < reference.size(); ++i)
    scale = std::max(scale, std::abs(static_cast<double>(reference.derived().coeff(i))));
  return scale;
}

template <typename A, typename B>
::testing::AssertionResult torquesAgree(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& reference,
                                        double relative) {
  if (actual.size() != reference.size())
    return ::testing::AssertionFailure() << "size " << actual.size() << " vs reference size " << reference.size();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    const double d = std::abs(static_cast<double>(actual.derived().coeff(i)) -
                              static_cast<double>(reference.derived().coeff(i)));
    if (!(d <= worst)) worst = std::isnan(d) ? INFINITY : d;
  }
  const double allowed = relative * torqueScale(reference);
  if (worst <= allowed) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |diff| " << roundTrip(worst) << " > " << roundTrip(allowed) << " ("
                                       << relative << " relative)" << listValues(actual, reference);
}

/// Matrices (poses, Jacobians): max |a - b| <= tol * max(1, max |b|).
template <typename A, typename B>
::testing::AssertionResult matricesAgree(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& reference,
                                         double relative) {
  if (actual.rows() != reference.rows() || actual.cols() != reference.cols())
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols() << " vs "
                                         << reference.rows() << "x" << reference.cols();
  const Eigen::MatrixXd a = actual.template cast<double>();
  const Eigen::MatrixXd b = reference.template cast<double>();
  const double worst = (a - b).cwiseAbs().maxCoeff();
  const double allowed = relative * std::max(1.0, b.cwiseAbs().maxCoeff());
  if (a.allFinite() && worst <= allowed) return ::testing::AssertionSuccess();
  Eigen::IOFormat full(17);
  std::ostringstream text;
  text << "max |diff| " << roundTrip(worst) << " > " << roundTrip(allowed) << "\nactual\n"
       << a.format(full) << "\nreference\n"
       << b.format(full);
  return ::testing::AssertionFailure() << text.str();
}

}  // namespace gravcomp_test
