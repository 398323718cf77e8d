#include "gravcomp/control/raven_gains.hpp"

#include "gravcomp/raven.hpp"

namespace gravcomp::control {

void ravenJointGains(Eigen::MatrixXd& kp, Eigen::MatrixXd& kd) {
  const Eigen::Matrix3d rotor = raven::motorTransmission();
  const Eigen::Matrix3d output = rotor / raven::kGearboxRatio;  // joint -> gearbox output angle
  kp = output.transpose() * Eigen::Vector3d(0.3, 0.3, 0.15).asDiagonal() * rotor;
  kd = output.transpose() * Eigen::Vector3d(0.008, 0.008, 0.012).asDiagonal() * rotor;
}

}  // namespace gravcomp::control
