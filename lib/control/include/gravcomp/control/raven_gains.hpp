#pragma once
// The RAVEN II software's gains, in joint space.

#include <Eigen/Core>

namespace gravcomp::control {

/// The RAVEN software's gains (motor space: torque at the gearbox output per rad of rotor, KP
/// 0.3, 0.3, 0.15 and KD 0.008, 0.008, 0.012), mapped to joint space through the cable-coupled
/// transmission: K = T_out^T KP T_rotor with T_out = T_rotor / 12.25 (docs/design.md §3).
void ravenJointGains(Eigen::MatrixXd& kp, Eigen::MatrixXd& kd);

}  // namespace gravcomp::control
