#pragma once
// The control law, one tick at a time: PD in joint space plus a gravity term — none (PD), static
// gravity (PD+SG), dynamic gravity from the accelerometer (PD+DG, or DG alone), or the exact
// rotating-base term (PD+exact). All terms are computed every tick, whichever is applied (thesis §4.2).
//
// tick() works on the generated LCM message types directly and never allocates, throws or locks.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/workspace.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_controller_status.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "gravcomp_lcm/lcmt_torque_command.hpp"
#include "sensor_estimators.hpp"
#include "targets.hpp"

namespace gravcomp::controller {

/// SG and DG alone hold the arm with no feedback: the thesis's §5.1.2 test, DG holding any pose by
/// hand at any tilt while SG drifts once the base tips.
enum class Mode : std::int8_t { PD = 0, PD_SG = 1, PD_DG = 2, DG = 3, PD_EXACT = 4, SG = 5 };
/// "pd", "pd+sg", "pd+dg", "dg", "sg", "pd+exact"; throws std::runtime_error on anything else.
Mode parseMode(const std::string& name);
const char* modeName(Mode mode);

struct ControllerConfig {
  Mode mode = Mode::PD_DG;
  Eigen::MatrixXd kp, kd;        ///< joint space, n x n: N m/rad (N/m) and N m s/rad (N s/m)
  /// Per joint, N m or N: commands are clipped to it. Empty: the URDF's effort limits (a joint
  /// without one is an error: nothing unbounded is ever commanded).
  Eigen::VectorXd max_torque;
  /// A joint state further than this outside the joint limits is rejected: rad for revolute
  /// joints, m for prismatic ones.
  double limit_margin_rad = 0.2, limit_margin_m = 0.02;
  /// A joint state faster than this is rejected: rad/s and m/s; the default is twice the URDF's
  /// velocity limit, or 50 rad/s and 5 m/s where it gives none.
  Eigen::VectorXd max_velocity;
  AccelerometerConfig accel;
  GyroConfig gyro;
  TargetConfig target;
};

class Controller {
 public:
  /// May allocate and throw (bad sizes, non-finite gains).
  Controller(const Chain<double, Dynamic>& chain, const ControllerConfig& config);

  void onAccelerometer(const gravcomp_lcm::lcmt_accelerometer& reading) noexcept;
  void onGyro(const gravcomp_lcm::lcmt_gyro& reading) noexcept;
  /// A joint state could not be decoded at all.
  void onMalformedState() noexcept { ++rejected_size_; flag_next_ |= gravcomp_lcm::lcmt_controller_status::FLAG_REJECTED_SIZE; }
  /// An accelerometer or gyro message could not be decoded, or held a NaN (found on arrival).
  void onMalformedSensor() noexcept { onMalformedState(); }
  void onNonFiniteSensor() noexcept { ++rejected_nan_; flag_next_ |= gravcomp_lcm::lcmt_controller_status::FLAG_REJECTED_NAN; }

  /// One control step for a joint state. Returns false (and fills only the status) when the
  /// state is rejected: wrong joint count or non-finite values. now_utime: controller clock.
  bool tick(const gravcomp_lcm::lcmt_joint_state& state, std::int64_t now_utime,
            gravcomp_lcm::lcmt_torque_command& command, gravcomp_lcm::lcmt_controller_status& status) noexcept;
  /// No joint state for `gap_us`: a status that says so (no command).
  void reportGap(std::int64_t now_utime, std::int64_t gap_us, gravcomp_lcm::lcmt_controller_status& status) noexcept;

  const TargetGenerator& target() const noexcept { return target_; }
  int ticks() const noexcept { return ticks_; }
  /// Joint count of the last state rejected for its size (0: none), for a one-time warning.
  int lastRejectedJointCount() const noexcept { return last_rejected_count_; }

 private:
  void fillCommon(std::int64_t now_utime, gravcomp_lcm::lcmt_controller_status& status) noexcept;

  const Chain<double, Dynamic>& chain_;
  ControllerConfig config_;
  Workspace<double, Dynamic> workspace_;
  GravityEstimator gravity_;
  GyroEstimator gyro_;
  TargetGenerator target_;
  Eigen::VectorXd q_, qdot_, q_desired_, error_, pd_, sg_, dg_, exact_, total_;
  std::int64_t start_utime_ = -1, last_state_utime_ = -1, longest_gap_ = 0;
  /// A reading stamped ahead of the newest joint state by more than this is rejected: its age
  /// could not be judged, so it could never go stale.
  bool aheadOfStates(std::int64_t reading_utime) const noexcept;
  bool withinLimits(const gravcomp_lcm::lcmt_joint_state& state) const noexcept;

  std::int32_t rejected_nan_ = 0, rejected_range_ = 0, rejected_size_ = 0, rejected_time_ = 0, rejected_limits_ = 0, flag_next_ = 0;
  bool have_run_ = false;
  std::int64_t run_id_ = 0;
  int ticks_ = 0, last_rejected_count_ = 0;
};

}  // namespace gravcomp::controller
