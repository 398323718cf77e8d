#pragma once
// One identification as gravcomp-identify runs it: the accelerometer's mounting (as given, or
// estimated with the masses), the mass parameters from every hold, the residuals per joint before
// and after, a 5-fold held-out prediction when there are at least 10 holds, and the identified
// URDF, loaded back and checked against the identification. Nothing is written to a file.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/identification/mounting.hpp"
#include "gravcomp/identification/result.hpp"
#include "gravcomp/identification/static_friction.hpp"
#include "gravcomp/identified_urdf.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp {

struct IdentifyOptions {
  /// The accelerometer's mounting (rad, URDF roll-pitch-yaw of R_BS): as it is, or where the
  /// estimate starts with estimate_mounting.
  Eigen::Vector3d sensor_rpy = Eigen::Vector3d::Zero();
  bool estimate_mounting = false;  ///< estimate R_BS with the masses
  bool estimate_bias = false;      ///< estimate a constant accelerometer bias (sensor frame)
  bool offsets = false;            ///< estimate a constant torque offset per joint (a URDF cannot carry it)
  /// Estimate each joint's static friction from the holds' pairs (Hold::pair, Hold::side), and
  /// identify the masses again from the holds with it taken out: a hold approached from below
  /// carries +f, from above -f, and a hold without its other side would bias the masses.
  bool friction = false;
};

struct IdentifyOutcome {
  identification::Result result;
  std::vector<std::string> joint_names, link_names, folded_joints;  ///< the chain's, for the texts
  Eigen::Vector3d sensor_rpy = Eigen::Vector3d::Zero();             ///< rad: as given, or estimated
  Eigen::Matrix3d sensor_rotation = Eigen::Matrix3d::Identity();    ///< R_BS, the same
  Eigen::Vector3d sensor_bias = Eigen::Vector3d::Zero();            ///< m/s^2, sensor frame; 0 unless estimated
  identification::MountingResult mounting;  ///< the estimate (when mounting_estimated or bias_estimated)
  bool mounting_estimated = false, bias_estimated = false, offsets_estimated = false;
  Eigen::VectorXd rms_before, rms_after;  ///< per joint: residual RMS of the nominal and the identified model (N m or N)
  Eigen::MatrixXd residuals;               ///< holds x joints: each hold's torque (less its friction) minus what the identified model predicts there
  identification::StaticFriction friction; ///< with IdentifyOptions::friction: from the residuals of the final model
  Eigen::VectorXd largest_torque;         ///< per joint: the largest |tau| over the holds
  Eigen::VectorXd held_out_rms;           ///< per joint: the k-fold prediction error; empty when folds is 0
  double held_out_worst = 0.0;            ///< the largest held-out |error|
  int folds = 0;                          ///< 0: fewer than 10 holds, nothing held out
  WrittenModel written;                   ///< the identified URDF
  /// The identified URDF, loaded back, gives the identified torques within 1e-9 of the largest
  /// hold torque (at least 1 N m). False is a bug: write nothing, and report it.
  bool written_ok = false;
};

/// Identifies the chain of `nominal_xml` (a URDF read from `source`, loaded with `urdf_options`)
/// from `holds` (of that chain: see holdsForChain()). Throws UrdfError for a URDF that does not
/// load or cannot be rewritten, gravcomp::ArgumentError for holds that do not fit the chain.
IdentifyOutcome identifyFromHolds(const std::string& nominal_xml, const std::string& source, const UrdfOptions& urdf_options,
                                  const std::vector<identification::Hold>& holds, const IdentifyOptions& options);

}  // namespace gravcomp
