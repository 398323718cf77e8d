#pragma once
// Running metrics of a controller run (thesis §5.0.1): per joint, the RMS position error, the RMS
// commanded torque and the PD term's share of it (RMS PD / RMS total), over the answered states
// after a settling time; with a transmission, the same shares per motor (motor torques T^-T tau,
// as the thesis measured them); and the RMS distance of the tool point from its target.

#include <cstdint>

#include <Eigen/Core>

#include "gravcomp/control/controller.hpp"

namespace gravcomp::control {

class RunMetrics {
 public:
  /// May allocate; add() never does.
  RunMetrics(int joints, double settle_seconds, const Eigen::MatrixXd& transmission = Eigen::MatrixXd());
  /// An answered state's output (state_utime in microseconds on the robot's clock).
  void add(const Output& output) noexcept;
  void noteGap(std::int64_t gap_us) noexcept;

  long ticks() const noexcept { return ticks_; }
  long samples() const noexcept { return samples_; }
  long gaps() const noexcept { return gaps_; }
  std::int64_t longestGapUs() const noexcept { return longest_gap_; }
  Eigen::VectorXd rmsError() const;
  Eigen::VectorXd rmsTorque() const;
  /// RMS PD / RMS total per joint; 0 where nothing was commanded.
  Eigen::VectorXd pdShare() const;
  /// m: RMS |tool target - tool position| (the Cartesian target's point, else the home's).
  double rmsToolError() const;
  /// Per motor (empty without a transmission): RMS motor torque and RMS PD / RMS total.
  Eigen::VectorXd motorRmsTorque() const;
  Eigen::VectorXd motorPdShare() const;

 private:
  double settle_;
  std::int64_t first_utime_ = 0;
  bool started_ = false;
  long samples_ = 0, ticks_ = 0, gaps_ = 0;
  std::int64_t longest_gap_ = 0;
  Eigen::VectorXd error_sq_, pd_sq_, total_sq_;
  Eigen::MatrixXd motor_from_joint_;  // T^-T
  Eigen::VectorXd motor_pd_, motor_total_, motor_pd_sq_, motor_total_sq_;
  double tool_sq_ = 0.0;
};

}  // namespace gravcomp::control
