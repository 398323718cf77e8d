#pragma once
// Truth models that differ from the nominal one, and static holds computed from them, for the
// identification tests: masses scaled by U(0.8, 1.2), centres of mass moved up to 15 mm per axis,
// optionally a point payload on the last link; poses uniform within the joint limits (or +-2.5
// rad / +-0.3 m); apparent gravity of 9.81 m/s^2 tilted up to a bound about a random horizontal
// axis, with small vertical accelerations; the holds file gravcomp-identify reads, and how far two
// models differ over holds.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "random_chain.hpp"

namespace gravcomp_test {

inline gravcomp::ChainSpec perturbedSpec(gravcomp::ChainSpec spec, RandomChainGenerator& random, double mass_fraction = 0.2,
                                         double com_shift = 0.015) {
  for (gravcomp::JointSpec& joint : spec.joints) {
    joint.link.mass *= random.uniform(1.0 - mass_fraction, 1.0 + mass_fraction);
    joint.link.com += Eigen::Vector3d(random.uniform(-com_shift, com_shift), random.uniform(-com_shift, com_shift),
                                      random.uniform(-com_shift, com_shift));
  }
  return spec;
}

inline double drawWithin(RandomChainGenerator& random, double lower, double upper, double fallback) {
  lower = std::isfinite(lower) ? lower : -fallback;
  upper = std::isfinite(upper) ? upper : fallback;
  return random.uniform(lower, upper);
}

/// Apparent gravity in B: 9.81 m/s^2 (times 1 + a small vertical acceleration) tilted by 15 % to
/// 100 % of `max_tilt` rad about a random horizontal axis (so well clear of the 2 degrees that make
/// a hold tilted). max_tilt 0: level.
inline Eigen::Vector3d drawGravity(RandomChainGenerator& random, double max_tilt) {
  const double heading = random.uniform(0.0, 2.0 * M_PI);
  const double tilt = max_tilt > 0.0 ? random.uniform(0.15 * max_tilt, max_tilt) : 0.0;
  const Eigen::Vector3d axis(std::cos(heading), std::sin(heading), 0.0);
  return Eigen::AngleAxisd(tilt, axis) * Eigen::Vector3d(0, 0, -9.81 * random.uniform(0.97, 1.03));
}

/// Holds from the truth chain: q within the limits, the truth's compensation as the torque (plus
/// Gaussian noise of `noise` N m / N), and the sensor's reading for a mounting R_BS and a bias.
inline std::vector<gravcomp::identification::Hold> makeHolds(const gravcomp::Chain<double, gravcomp::Dynamic>& truth,
                                                              RandomChainGenerator& random, int count, double max_tilt,
                                                              double noise = 0.0,
                                                              const Eigen::Matrix3d& mounting = Eigen::Matrix3d::Identity(),
                                                              const Eigen::Vector3d& bias = Eigen::Vector3d::Zero()) {
  std::vector<gravcomp::identification::Hold> holds;
  const int n = truth.size();
  for (int k = 0; k < count; ++k) {
    gravcomp::identification::Hold hold;
    hold.q.resize(n);
    for (int i = 0; i < n; ++i)
      hold.q[i] = drawWithin(random, truth.lowerLimits()[i], truth.upperLimits()[i],
                             truth.jointType(i) == gravcomp::JointType::Revolute ? 2.5 : 0.3);
    const Eigen::Vector3d g = drawGravity(random, max_tilt);
    hold.tau = gravcomp::compensation(truth, hold.q, g);
    for (int i = 0; i < n; ++i) hold.tau[i] += noise * random.normal();
    hold.specific_force = mounting.transpose() * (-g) + bias;
    holds.push_back(hold);
  }
  return holds;
}

/// G(q, g) of identified parameters theta (5n, offsets last) on the nominal chain's geometry.
inline Eigen::VectorXd predict(const gravcomp::Chain<double, gravcomp::Dynamic>& nominal, const Eigen::VectorXd& theta,
                               const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const int n = nominal.size();
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(nominal);
  Eigen::MatrixXd y(n, 4 * n);
  if (gravcomp::gravityRegressor(nominal, ws, q, g, y) != gravcomp::Status::Ok) return Eigen::VectorXd::Constant(n, NAN);
  return y * theta.head(4 * n) + theta.tail(n);
}

/// The rank of the holds' stacked regressor in the length-scaled parameters (masses divided by
/// the chain's reach, as the identifier compares them), from the singular values of every row: an
/// SVD of the stack, not the identifier's factor.
inline int stackedRank(const gravcomp::Chain<double, gravcomp::Dynamic>& chain,
                       const std::vector<gravcomp::identification::Hold>& holds, double tolerance = 1e-6) {
  const int n = chain.size();
  Eigen::MatrixXd stacked(n * static_cast<Eigen::Index>(holds.size()), 4 * n);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
  Eigen::MatrixXd y(n, 4 * n);
  for (std::size_t k = 0; k < holds.size(); ++k) {
    if (gravcomp::gravityRegressor(chain, ws, holds[k].q, -holds[k].specific_force, y) != gravcomp::Status::Ok) return -1;
    stacked.middleRows(n * static_cast<Eigen::Index>(k), n) = y;
  }
  for (int j = 0; j < n; ++j) stacked.col(4 * j) /= gravcomp::identification::lengthScale(chain);
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
  return static_cast<int>((s.array() > tolerance * s[0]).count());
}

/// Largest |tau| over the holds.
inline double largestTorque(const std::vector<gravcomp::identification::Hold>& holds) {
  double m = 0.0;
  for (const auto& h : holds) m = std::max(m, h.tau.cwiseAbs().maxCoeff());
  return m;
}

/// The holds file (CSV, 17 digits) of `holds`, columns in a shuffled order with an ignored extra column.
inline std::string holdsCsv(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, const std::vector<gravcomp::identification::Hold>& holds) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "f_z,comment";
  for (const std::string& j : chain.jointNames()) csv << ",tau_" << j << ",q_" << j;
  csv << ",f_x,f_y\n";
  for (const gravcomp::identification::Hold& h : holds) {
    csv << h.specific_force.z() << ",x";
    for (int i = 0; i < chain.size(); ++i) csv << "," << h.tau[i] << "," << h.q[i];
    csv << "," << h.specific_force.x() << "," << h.specific_force.y() << "\n";
  }
  return csv.str();
}

/// The largest |difference| of two models' compensation over the holds' poses and gravities.
inline double worstError(const gravcomp::Chain<double, gravcomp::Dynamic>& model, const gravcomp::Chain<double, gravcomp::Dynamic>& truth,
                         const std::vector<gravcomp::identification::Hold>& holds) {
  double worst = 0.0;
  for (const gravcomp::identification::Hold& h : holds) {
    const Eigen::Vector3d g = -h.specific_force;
    worst = std::max(worst, (gravcomp::compensation(model, h.q, g) - gravcomp::compensation(truth, h.q, g)).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace gravcomp_test
