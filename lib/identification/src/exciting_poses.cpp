#include "gravcomp/identification/exciting_poses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "gravcomp/batch.hpp"
#include "gravcomp/identification/mass_identifier.hpp"
#include "gravcomp/regressor.hpp"

namespace gravcomp::identification {
namespace {

// The k-th element of the van der Corput sequence in base `base`.
double radicalInverse(long k, int base) {
  double result = 0.0, fraction = 1.0 / base;
  for (; k > 0; k /= base, fraction /= base) result += fraction * static_cast<double>(k % base);
  return result;
}

int prime(int i) {
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97};
  return primes[i % 25] + (i / 25) * 100;  // past 25 joints the bases need only differ
}

double logDet(const Eigen::MatrixXd& m) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(m);
  return ldlt.vectorD().array().max(1e-300).log().sum();
}

}  // namespace

std::vector<Eigen::VectorXd> excitingPoses(const Chain<double, Dynamic>& chain, int count, int candidates) {
  const int n = chain.size(), p = kParametersPerLink * n;
  count = std::max(count, 1);
  candidates = std::max(candidates, count);
  Eigen::VectorXd lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    const double fallback = chain.jointType(i) == JointType::Revolute ? 2.5 : 0.3;
    const double lo = std::isfinite(chain.lowerLimits()[i]) ? chain.lowerLimits()[i] : -fallback;
    const double hi = std::isfinite(chain.upperLimits()[i]) ? chain.upperLimits()[i] : fallback;
    lower[i] = lo + 0.1 * (hi - lo);
    upper[i] = hi - 0.1 * (hi - lo);
  }
  std::vector<Eigen::Vector3d> tilts{Eigen::Vector3d(0, 0, -kStandardGravity)};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& axis : axes)
    for (double sign : {-1.0, 1.0}) tilts.push_back(Eigen::AngleAxisd(sign * 15.0 * M_PI / 180.0, axis) * tilts[0]);

  const double length = lengthScale(chain);
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(p);
  for (int j = 0; j < n; ++j) scale[kParametersPerLink * j] = 1.0 / length;
  // The candidates' regressors under every tilt, a chunk of candidates per regressorBatch call.
  const int tilt_count = static_cast<int>(tilts.size()), chunk = 32;
  BatchWorkspace<double> batch(chain);
  std::vector<Eigen::VectorXd> pool;
  std::vector<Eigen::MatrixXd> information;
  for (int first = 0; first < candidates; first += chunk) {
    const int in_chunk = std::min(chunk, candidates - first);
    Eigen::MatrixXd q(n, in_chunk * tilt_count), y(n, p * in_chunk * tilt_count);
    Eigen::Matrix3Xd g(3, in_chunk * tilt_count);
    for (int c = 0; c < in_chunk; ++c) {
      for (int i = 0; i < n; ++i) q(i, c * tilt_count) = lower[i] + (upper[i] - lower[i]) * radicalInverse(first + c + 1, prime(i));
      for (int t = 0; t < tilt_count; ++t) {
        q.col(c * tilt_count + t) = q.col(c * tilt_count);
        g.col(c * tilt_count + t) = tilts[static_cast<std::size_t>(t)];
      }
    }
    // A hold it cannot compute (a non-finite limit) is a zero block: it adds no information.
    [[maybe_unused]] const Status status = regressorBatch(chain, batch, q, g, y);
    for (int c = 0; c < in_chunk; ++c) {
      Eigen::MatrixXd info = Eigen::MatrixXd::Zero(p, p);
      for (int t = 0; t < tilt_count; ++t) {
        const Eigen::MatrixXd ys = y.middleCols(static_cast<Eigen::Index>(p) * (c * tilt_count + t), p) * scale.asDiagonal();
        info.noalias() += ys.transpose() * ys;
      }
      pool.push_back(q.col(c * tilt_count));
      information.push_back(info);
    }
  }
  // Regularized so that log det is finite while combinations no pose can load stay out of it.
  double largest = 0.0;
  for (const Eigen::MatrixXd& info : information) largest = std::max(largest, info.diagonal().maxCoeff());
  Eigen::MatrixXd total = 1e-6 * std::max(largest, 1e-12) * Eigen::MatrixXd::Identity(p, p);
  std::vector<Eigen::VectorXd> chosen;
  std::vector<bool> used(pool.size(), false);
  for (int c = 0; c < count; ++c) {
    double best = -std::numeric_limits<double>::infinity();
    std::size_t pick = 0;
    for (std::size_t k = 0; k < pool.size(); ++k) {
      if (used[k]) continue;
      const double value = logDet(total + information[k]);
      if (value > best) {
        best = value;
        pick = k;
      }
    }
    used[pick] = true;
    total += information[pick];
    chosen.push_back(pool[pick]);
  }
  return chosen;
}

}  // namespace gravcomp::identification
