#pragma once
// The accelerometer's mounting rotation R_BS (and optionally a constant bias, sensor frame)
// estimated together with the mass parameters, from holds that carry the sensor's own reading
// (docs/design.md §8). Offline: it allocates and keeps every hold.

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/identification/result.hpp"

namespace gravcomp::identification {

/// One static hold as recorded: joint positions (rad, m), the torques that held them (N m, N),
/// the accelerometer's specific force in its own frame (m/s^2), and folded joints' positions.
struct Hold {
  Eigen::VectorXd q, tau;
  Eigen::Vector3d specific_force = Eigen::Vector3d(0, 0, 9.81);
  std::vector<std::pair<int, double>> folded;  ///< (Chain::foldedIndex, value); others stay as they are
  /// --target identify's pairs: the pose's pair and the side it was approached from (-1 below,
  /// +1 above); -1 and 0 for a hold of no pair. Only static friction reads them.
  long pair = -1;
  int side = 0;
};

struct MountingSettings {
  bool estimate_rotation = true;
  bool estimate_bias = false;
  Eigen::Matrix3d initial_rotation = Eigen::Matrix3d::Identity();  ///< R_BS to start from (and prefer)
  int max_iterations = 100;
  /// Beyond this many holds an evenly spaced subset estimates the mounting (each hold kept costs
  /// three n x 4n regressors); MassIdentifier then takes them all.
  int max_holds = 2000;
};

struct MountingResult {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_BS: sensor axes in B
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          ///< m/s^2, sensor frame: reading = true + bias
  int iterations = 0;
  int holds_used = 0;
  bool converged = false;
  double residual_rms = 0.0;   ///< N m or N, the joint fit with these sensor parameters
  /// Rotation axes and bias components the holds could not fix, 0..3 each: left as given (the
  /// initial rotation, no bias).
  int unobservable_rotation = 0, unobservable_bias = 0;
};

/// Apparent gravity in B from a reading: g_B = -R_BS (f_S - bias).
inline Eigen::Vector3d apparentGravity(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias, const Eigen::Vector3d& specific_force) {
  return -(rotation * (specific_force - bias));
}

/// Gauss-Newton on the mass parameters, the mounting rotation and the bias jointly, started from
/// the 24 quarter-turn rotations of the initial one (any mounting is reachable). Sets the chain's
/// folded joints hold by hold. Throws gravcomp::ArgumentError (before any iteration) for an empty
/// list, a hold of the wrong size, a non-finite value or a folded joint it cannot set.
MountingResult estimateMounting(Chain<double, Dynamic>& chain, const std::vector<Hold>& holds, const Settings& settings,
                                const MountingSettings& mounting);

}  // namespace gravcomp::identification
