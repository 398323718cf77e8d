// Holds to an identification, predictions at holds, and k-fold cross-validation.

#include "gravcomp/identification/cross_validation.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "gravcomp/batch.hpp"
#include "gravcomp/identification/mass_identifier.hpp"
#include "gravcomp/regressor.hpp"

namespace gravcomp::identification {

Result identifyHolds(Chain<double, Dynamic>& chain, const std::vector<Hold>& holds, const std::vector<std::size_t>& which,
                     const Settings& settings, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias) {
  // Every hold's regressor in one batch, then each folded into the identifier in turn.
  const int n = chain.size();
  const Eigen::Index per_hold = kParametersPerLink * n, count = static_cast<Eigen::Index>(which.size());
  Eigen::MatrixXd q(n, count), y(n, per_hold * count);
  Eigen::Matrix3Xd g(3, count);
  for (Eigen::Index c = 0; c < count; ++c) {
    const Hold& hold = holds.at(which[static_cast<std::size_t>(c)]);
    if (hold.q.size() != n) throw ArgumentError("hold " + std::to_string(which[static_cast<std::size_t>(c)] + 1) + " has the wrong number of joints");
    q.col(c) = hold.q;
    g.col(c) = apparentGravity(rotation, bias, hold.specific_force);
  }
  BatchWorkspace<double> batch(chain);
  // When the batch could not compute a hold (its block is zero), every hold goes through addHold
  // instead, which computes its own regressor and refuses the bad one as before.
  const bool all_computed = regressorBatch(chain, batch, q, g, y) == Status::Ok;
  MassIdentifier<Dynamic> identifier(chain, settings);
  for (Eigen::Index c = 0; c < count; ++c) {
    const std::size_t k = which[static_cast<std::size_t>(c)];
    for (const auto& [index, value] : holds[k].folded) (void)chain.setFoldedJoint(index, value);
    const Status status = all_computed ? identifier.addHoldWithRegressor(y.middleCols(per_hold * c, per_hold), g.col(c), holds[k].tau)
                                       : identifier.addHold(holds[k].q, g.col(c), holds[k].tau);
    if (status != Status::Ok) throw ArgumentError("hold " + std::to_string(k + 1) + " could not be used (a non-finite value)");
  }
  return identifier.solve();
}

HoldPredictor::HoldPredictor(Chain<double, Dynamic>& chain, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias)
    : chain_(chain), rotation_(rotation), bias_(bias), own_(MassIdentifier<Dynamic>(chain).nominal()), ws_(chain),
      y_(chain.size(), kParametersPerLink * chain.size()) {}

Eigen::VectorXd HoldPredictor::operator()(const Eigen::VectorXd& theta, const Hold& hold) {
  const int n = chain_.size(), per_link = kParametersPerLink * n;
  for (const auto& [index, value] : hold.folded) (void)chain_.setFoldedJoint(index, value);
  if (theta.size() != (kParametersPerLink + 1) * n ||
      gravityRegressor(chain_, ws_, hold.q, apparentGravity(rotation_, bias_, hold.specific_force), y_) != Status::Ok)
    return Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  const Eigen::VectorXd total = massParameters(chain_) + theta.head(per_link) - own_.head(per_link);
  return y_ * total + theta.tail(n);
}

CrossValidation crossValidate(Chain<double, Dynamic>& chain, const std::vector<Hold>& holds, const Settings& settings,
                              const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias, int folds) {
  if (folds < 2 || holds.size() < static_cast<std::size_t>(folds))
    throw ArgumentError("crossValidate: " + std::to_string(folds) + " folds of " + std::to_string(holds.size()) +
                        " holds (at least 2 folds, and a hold per fold)");
  CrossValidation out;
  out.folds = folds;
  out.rms = Eigen::VectorXd::Zero(chain.size());
  HoldPredictor predicted(chain, rotation, bias);
  const std::size_t stride = static_cast<std::size_t>(folds);
  for (std::size_t fold = 0; fold < stride; ++fold) {
    std::vector<std::size_t> training;
    for (std::size_t k = 0; k < holds.size(); ++k)
      if (k % stride != fold) training.push_back(k);
    const Result part = identifyHolds(chain, holds, training, settings, rotation, bias);
    for (std::size_t k = fold; k < holds.size(); k += stride) {
      const Eigen::VectorXd e = (holds[k].tau - predicted(part.theta, holds[k])).cwiseAbs();
      out.rms += e.cwiseAbs2();
      // NaN stays NaN: std::max would keep the old value.
      out.worst = e.allFinite() ? std::max(out.worst, e.maxCoeff()) : std::numeric_limits<double>::quiet_NaN();
    }
  }
  out.rms = (out.rms / static_cast<double>(holds.size())).cwiseSqrt();
  return out;
}

}  // namespace gravcomp::identification
