#pragma once
// The torques identified parameters predict at a hold, for gravcomp-identify's residuals and its
// check of the written URDF.

#include <Eigen/Core>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"

namespace gravcomp::identify {

// G of parameters theta at a hold: the identified links plus the chain's folded bodies (as they
// are at that hold) and the offsets.
class Predictor {
 public:
  Predictor(Chain<double, Dynamic>& chain, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias)
      : chain_(chain), rotation_(rotation), bias_(bias), own_(identification::MassIdentifier<Dynamic>(chain).nominal()), ws_(chain),
        y_(chain.size(), 4 * chain.size()) {}

  Eigen::VectorXd operator()(const Eigen::VectorXd& theta, const identification::Hold& h) {
    for (const auto& [index, value] : h.folded) (void)chain_.setFoldedJoint(index, value);
    const int n = chain_.size();
    const Eigen::VectorXd total = massParameters(chain_) + theta.head(4 * n) - own_.head(4 * n);
    if (gravityRegressor(chain_, ws_, h.q, identification::apparentGravity(rotation_, bias_, h.specific_force), y_) != Status::Ok) return Eigen::VectorXd::Zero(n);
    return y_ * total + theta.tail(n);
  }

 private:
  Chain<double, Dynamic>& chain_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d bias_;
  Eigen::VectorXd own_;  // the links' own parameters, without folded bodies
  Workspace<double, Dynamic> ws_;
  Eigen::MatrixXd y_;
};

}  // namespace gravcomp::identify
