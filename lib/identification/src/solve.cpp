// The identification's solver: an eigendecomposition of the length-scaled normal equations
// (equivalent to an SVD of the stacked regressor), minimum-norm updates from nominal, and an
// active set that holds negative masses at zero (docs/design.md §8).

#include "gravcomp/identification/normal_equations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "gravcomp/regressor.hpp"

namespace gravcomp::identification {
namespace {

constexpr int kPerLink = kParametersPerLink;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// theta = scale .* theta_scaled: masses are compared as m * L, offsets as offset / g.
Eigen::VectorXd scaling(const ProblemDescription& problem) {
  const int n = problem.links;
  Eigen::VectorXd d = Eigen::VectorXd::Ones((kPerLink + 1) * n);
  for (int j = 0; j < n; ++j) d[kPerLink * j] = 1.0 / problem.length_scale;
  d.tail(n).setConstant(problem.gravity);
  return d;
}

// The eigenpairs of a scaled normal matrix above the rank threshold, largest first.
struct Spectrum {
  Eigen::MatrixXd vectors;  // identified directions (columns)
  Eigen::VectorXd values;
  Eigen::MatrixXd null_vectors;
};

Spectrum decompose(const Eigen::MatrixXd& scaled, double threshold) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
  const Eigen::Index p = scaled.rows();
  std::vector<Eigen::Index> kept, dropped;
  for (Eigen::Index k = p - 1; k >= 0; --k) (eigen.eigenvalues()[k] > threshold ? kept : dropped).push_back(k);
  Spectrum s;
  s.vectors.resize(p, static_cast<Eigen::Index>(kept.size()));
  s.values.resize(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    s.vectors.col(static_cast<Eigen::Index>(k)) = eigen.eigenvectors().col(kept[k]);
    s.values[static_cast<Eigen::Index>(k)] = eigen.eigenvalues()[kept[k]];
  }
  s.null_vectors.resize(p, static_cast<Eigen::Index>(dropped.size()));
  for (std::size_t k = 0; k < dropped.size(); ++k) s.null_vectors.col(static_cast<Eigen::Index>(k)) = eigen.eigenvectors().col(dropped[k]);
  return s;
}

double conditionOf(const Spectrum& s) {
  if (s.values.size() == 0) return 0.0;
  return std::sqrt(s.values[0] / s.values[s.values.size() - 1]);
}

std::string describe(const Eigen::VectorXd& direction, const std::vector<std::string>& names, const std::vector<bool>& enabled) {
  std::vector<Eigen::Index> order;
  for (Eigen::Index k = 0; k < direction.size(); ++k)
    if (enabled[static_cast<std::size_t>(k)] && std::abs(direction[k]) > 1e-9) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return std::abs(direction[a]) > std::abs(direction[b]); });
  std::string text;
  const double largest = order.empty() ? 0.0 : std::abs(direction[order[0]]);
  for (std::size_t k = 0; k < order.size() && k < 4; ++k) {
    if (std::abs(direction[order[k]]) < 0.1 * largest) break;
    char term[32];
    std::snprintf(term, sizeof term, "%+.2f ", direction[order[k]]);
    text += (text.empty() ? "" : " ") + std::string(term) + names[static_cast<std::size_t>(order[k])];
  }
  return text.empty() ? "(none)" : text;
}

}  // namespace

std::vector<std::string> parameterNames(const ProblemDescription& problem) {
  std::vector<std::string> names;
  for (int j = 0; j < problem.links; ++j)
    for (const char* suffix : {".m", ".mcx", ".mcy", ".mcz"}) names.push_back(problem.link_names[static_cast<std::size_t>(j)] + suffix);
  for (int j = 0; j < problem.links; ++j) names.push_back(problem.joint_names[static_cast<std::size_t>(j)] + ".offset");
  return names;
}

Result solve(const NormalEquations& level, const NormalEquations& tilted, const ProblemDescription& problem,
             const Settings& settings) {
  const int n = problem.links, p = (kPerLink + 1) * n;
  const Eigen::VectorXd d = scaling(problem);
  const Eigen::MatrixXd a_all = level.a + tilted.a;
  const Eigen::VectorXd b_all = level.b + tilted.b;
  const double c_all = level.c + tilted.c;
  const int rows = level.rows + tilted.rows;
  std::vector<bool> enabled(static_cast<std::size_t>(p), true);
  if (!settings.offsets)
    for (int k = kPerLink * n; k < p; ++k) enabled[static_cast<std::size_t>(k)] = false;
  const std::vector<std::string> names = parameterNames(problem);

  const auto scaledMatrix = [&](const Eigen::MatrixXd& a, const std::vector<bool>& free) {
    Eigen::MatrixXd s = d.asDiagonal() * a * d.asDiagonal();
    for (int k = 0; k < p; ++k)
      if (!free[static_cast<std::size_t>(k)]) {
        s.row(k).setZero();
        s.col(k).setZero();
      }
    return s;
  };
  // Singular values of the stacked regressor are square roots of these eigenvalues.
  const Eigen::VectorXd all_values = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaledMatrix(a_all, enabled), Eigen::EigenvaluesOnly).eigenvalues();
  const double largest = all_values.size() > 0 ? std::max(all_values.maxCoeff(), 0.0) : 0.0;
  const double threshold = std::max(largest * settings.rank_tolerance * settings.rank_tolerance, std::numeric_limits<double>::min());

  // Masses stay physical in two steps. A link whose mass comes out negative (or zero with a first
  // moment) is first moved, along the data's blind directions only (no change in fit), to no mass
  // and no first moment; where the data themselves ask for it, the link is pinned there and the
  // rest refitted.
  std::vector<bool> free = enabled;
  Eigen::VectorXd start = problem.nominal;
  Result result;
  Spectrum spectrum;
  Eigen::VectorXd theta;
  double nominal_mass = 0.0;
  for (int j = 0; j < n; ++j) nominal_mass += std::abs(problem.nominal[kPerLink * j]);
  const double negligible = 1e-12 * std::max(nominal_mass, 1.0), negligible_moment = negligible * problem.length_scale;
  // Not a body: a negative mass, or (next to) no mass with a first moment (a URDF cannot say it).
  const auto unphysicalLinks = [&](const Eigen::VectorXd& t) {
    std::vector<int> out;
    for (int j = 0; j < n; ++j) {
      if (!free[static_cast<std::size_t>(kPerLink * j)]) continue;
      const double mass = t[kPerLink * j];
      if (!(mass >= -negligible) || (mass <= negligible && !(t.segment<3>(kPerLink * j + 1).norm() <= negligible_moment))) out.push_back(j);
    }
    return out;
  };
  for (int round = 0; round <= n; ++round) {
    spectrum = decompose(scaledMatrix(a_all, free), threshold);
    // Normal equations in the scaled update: (D A D) delta = D (b - A start); delta min-norm.
    Eigen::VectorXd rhs = d.cwiseProduct(b_all - a_all * start);
    for (int k = 0; k < p; ++k)
      if (!free[static_cast<std::size_t>(k)]) rhs[k] = 0.0;
    const Eigen::VectorXd coords = spectrum.vectors.transpose() * rhs;
    const Eigen::VectorXd delta = spectrum.vectors * coords.cwiseQuotient(spectrum.values);
    theta = start + d.cwiseProduct(delta);

    // Along the blind directions of free parameters only: each unphysical link to no mass and no
    // first moment, adding links as the move makes others unphysical.
    Eigen::MatrixXd blind = d.asDiagonal() * spectrum.null_vectors;
    for (int k = 0; k < p; ++k)
      if (!free[static_cast<std::size_t>(k)]) blind.row(k).setZero();
    std::vector<int> zeroed;
    Eigen::VectorXd moved = theta;
    bool fits = true;
    for (int pass = 0; pass < n; ++pass) {
      bool added = false;
      for (int j : unphysicalLinks(moved))
        if (std::find(zeroed.begin(), zeroed.end(), j) == zeroed.end()) {
          zeroed.push_back(j);
          added = true;
        }
      if (!added) break;
      Eigen::MatrixXd select = Eigen::MatrixXd::Zero(kPerLink * static_cast<Eigen::Index>(zeroed.size()), p);
      for (std::size_t z = 0; z < zeroed.size(); ++z)
        for (int k = 0; k < kPerLink; ++k) select(kPerLink * static_cast<Eigen::Index>(z) + k, kPerLink * zeroed[z] + k) = 1.0;
      const Eigen::MatrixXd reach = select * blind;
      const Eigen::VectorXd shift = reach.completeOrthogonalDecomposition().solve(-(select * theta));
      moved = theta + blind * shift;
      const double missed = (select * moved).norm(), wanted = (select * theta).norm();
      if (!std::isfinite(missed) || !(missed <= 1e-9 * (1.0 + wanted))) {  // the data ask for it
        fits = false;
        break;
      }
    }
    if (fits) {
      for (int j : zeroed) {
        PhysicalFix fix;
        fix.link = j;
        fix.unconstrained_mass = theta[kPerLink * j];
        fix.changes_fit = false;
        fix.reason = "link '" + problem.link_names[static_cast<std::size_t>(j)] +
                     "': the smallest change from nominal gave it " +
                     (theta[kPerLink * j] < 0 ? "a negative mass" : "a first moment without mass") +
                     "; moved to 0 kg with no first moment along combinations the holds cannot see (the fit is unchanged)";
        result.fixes.push_back(fix);
        moved.segment(kPerLink * j, kPerLink).setZero();
      }
      theta = moved;
      break;
    }
    std::vector<int> candidates = unphysicalLinks(theta);
    if (candidates.empty()) candidates = zeroed;
    int worst = candidates.front();
    for (int j : candidates)
      if (theta[kPerLink * j] < theta[kPerLink * worst]) worst = j;
    PhysicalFix fix;
    fix.link = worst;
    fix.unconstrained_mass = theta[kPerLink * worst];
    char text[260];
    std::snprintf(text, sizeof text,
                  "link '%s': the holds themselves give it a mass of %.4g kg%s, which no body has; held at 0 kg with no "
                  "first moment and the rest refitted",
                  problem.link_names[static_cast<std::size_t>(worst)].c_str(), fix.unconstrained_mass,
                  fix.unconstrained_mass >= 0 ? " with a first moment" : "");
    fix.reason = text;
    result.fixes.push_back(fix);
    for (int k = 0; k < kPerLink; ++k) {
      free[static_cast<std::size_t>(kPerLink * worst + k)] = false;
      start[kPerLink * worst + k] = 0.0;
    }
  }
  for (int j = 0; j < n; ++j) theta[kPerLink * j] = std::max(theta[kPerLink * j], 0.0);  // rounding below zero

  result.theta = theta;
  result.holds = level.holds + tilted.holds;
  result.tilted_holds = tilted.holds;
  result.parameter_count = static_cast<int>(std::count(enabled.begin(), enabled.end(), true));
  result.rank = static_cast<int>(spectrum.values.size());
  result.condition = conditionOf(spectrum);
  result.length_scale = problem.length_scale;
  const auto rss = [&](const Eigen::VectorXd& t) { return std::max(0.0, t.dot(a_all * t) - 2.0 * b_all.dot(t) + c_all); };
  result.residual_rms_nominal = rows > 0 ? std::sqrt(rss(problem.nominal) / rows) : 0.0;
  result.residual_rms = rows > 0 ? std::sqrt(rss(theta) / rows) : 0.0;
  const int dof = rows - result.rank;
  const double variance = dof > 0 ? rss(theta) / dof : kNaN;
  result.sigma_residual = std::sqrt(variance);

  // Covariance of the scaled parameters over the identified directions.
  const Eigen::MatrixXd covariance = variance * spectrum.vectors * spectrum.values.cwiseInverse().asDiagonal() * spectrum.vectors.transpose();
  for (int k = 0; k < p; ++k) {
    if (!enabled[static_cast<std::size_t>(k)]) continue;
    ParameterEstimate e;
    e.name = names[static_cast<std::size_t>(k)];
    e.nominal = problem.nominal[k];
    e.value = theta[k];
    e.sigma = d[k] * std::sqrt(std::max(0.0, covariance(k, k)));
    e.determined = spectrum.vectors.row(k).squaredNorm();
    if (!std::isfinite(variance) || e.determined < 1e-9) e.sigma = kNaN;  // nothing measured it
    result.parameters.push_back(e);
  }
  const auto combination = [&](const Eigen::VectorXd& u) {
    Combination c;
    c.direction = u;
    c.value = u.dot(theta.cwiseQuotient(d));
    c.sigma = std::isfinite(variance) ? std::sqrt(std::max(0.0, u.dot(covariance * u))) : kNaN;
    c.text = describe(u, names, enabled);
    return c;
  };
  for (Eigen::Index k = 0; k < spectrum.vectors.cols(); ++k) result.identified.push_back(combination(spectrum.vectors.col(k)));
  for (Eigen::Index k = 0; k < spectrum.null_vectors.cols(); ++k) {
    const Eigen::VectorXd u = spectrum.null_vectors.col(k);
    double weight = 0.0;  // directions of disabled or pinned parameters are not news
    for (int r = 0; r < p; ++r)
      if (free[static_cast<std::size_t>(r)]) weight += u[r] * u[r];
    if (weight > 0.5) result.kept_nominal.push_back(combination(u));
  }

  // What the level holds alone identify, and what only the tilted ones add.
  const Spectrum level_spectrum = decompose(scaledMatrix(level.a, free), threshold);
  result.rank_level = static_cast<int>(level_spectrum.values.size());
  result.condition_level = conditionOf(level_spectrum);
  if (result.rank > result.rank_level) {
    const Eigen::MatrixXd beyond = spectrum.vectors - level_spectrum.vectors * (level_spectrum.vectors.transpose() * spectrum.vectors);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(beyond, Eigen::ComputeThinU);
    for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k)
      if (svd.singularValues()[k] > 0.5) result.tilt_only.push_back(combination(svd.matrixU().col(k)));
  }
  return result;
}

}  // namespace gravcomp::identification
