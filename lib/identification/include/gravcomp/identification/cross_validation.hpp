#pragma once
// Identification from recorded holds (each with the accelerometer's reading), the torques a
// model predicts at them, and k-fold cross-validation: the offline steps of gravcomp-identify,
// over MassIdentifier. They allocate; call them off the control thread.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/identification/mounting.hpp"
#include "gravcomp/identification/result.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp::identification {

/// Identifies the holds listed in `which` (indices into `holds`), each with apparent gravity
/// apparentGravity(rotation, bias, specific_force), rotation = R_BS. Sets the chain's folded
/// joints hold by hold. Throws gravcomp::ArgumentError naming the hold (1-based) for one of the
/// wrong size or one MassIdentifier refuses (a non-finite or huge value).
Result identifyHolds(Chain<double, Dynamic>& chain, const std::vector<Hold>& holds, const std::vector<std::size_t>& which,
                     const Settings& settings, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias);

/// The torques (N m, N) parameters theta (5n, as Result::theta) predict at a hold: the links as
/// theta says, the chain's folded bodies as they are at that hold (it sets them), the offsets.
/// The chain is held by reference and must outlive the predictor.
class HoldPredictor {
 public:
  HoldPredictor(Chain<double, Dynamic>& chain, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias);
  /// NaN in every entry when the hold's regressor cannot be computed (a wrong size or a
  /// non-finite value), so that an error against it is never mistaken for none.
  Eigen::VectorXd operator()(const Eigen::VectorXd& theta, const Hold& hold);

 private:
  Chain<double, Dynamic>& chain_;
  Eigen::Matrix3d rotation_;  // R_BS
  Eigen::Vector3d bias_;
  Eigen::VectorXd own_;  // the links' own parameters, without folded bodies
  Workspace<double, Dynamic> ws_;
  Eigen::MatrixXd y_;
};

/// What held-out holds say of an identification: per joint the RMS of the prediction error over
/// every hold, and the largest |error| (N m or N). Non-finite when some prediction was.
struct CrossValidation {
  int folds = 0;
  Eigen::VectorXd rms;
  double worst = 0.0;
};

/// k-fold cross-validation: hold k belongs to fold k % folds, and each fold is predicted by the
/// model identifyHolds() finds from the other folds, with the mounting as given. Throws
/// gravcomp::ArgumentError unless folds >= 2 and there are at least `folds` holds.
CrossValidation crossValidate(Chain<double, Dynamic>& chain, const std::vector<Hold>& holds, const Settings& settings,
                              const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias, int folds = 5);

}  // namespace gravcomp::identification
