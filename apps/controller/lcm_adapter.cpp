#include "lcm_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gravcomp::controller {
namespace {
using Status = gravcomp_lcm::lcmt_controller_status;
constexpr int kMax = gravcomp_lcm::lcmt_joint_state::MAX_JOINTS;

// The library's flags and modes are the message's, bit for bit.
static_assert(control::flag::kNoSensor == Status::FLAG_NO_SENSOR && control::flag::kSensorStale == Status::FLAG_SENSOR_STALE &&
              control::flag::kGravityRamp == Status::FLAG_GRAVITY_RAMP && control::flag::kNonFiniteInput == Status::FLAG_REJECTED_NAN &&
              control::flag::kOutOfRange == Status::FLAG_REJECTED_RANGE && control::flag::kSizeMismatch == Status::FLAG_REJECTED_SIZE &&
              control::flag::kPlantGap == Status::FLAG_PLANT_GAP && control::flag::kNoGyro == Status::FLAG_NO_GYRO &&
              control::flag::kSaturated == Status::FLAG_SATURATED && control::flag::kIkLimited == Status::FLAG_IK_LIMITED &&
              control::flag::kBadTime == Status::FLAG_REJECTED_TIME && control::flag::kTermFailed == Status::FLAG_TERM_FAILED &&
              control::flag::kBeyondLimits == Status::FLAG_REJECTED_LIMITS &&
                  control::flag::kEstimateFailed == Status::FLAG_ESTIMATE_FAILED);
static_assert(static_cast<int>(control::Mode::PD) == Status::MODE_PD && static_cast<int>(control::Mode::PD_SG) == Status::MODE_PD_SG &&
              static_cast<int>(control::Mode::PD_DG) == Status::MODE_PD_DG && static_cast<int>(control::Mode::DG) == Status::MODE_DG &&
              static_cast<int>(control::Mode::PD_EXACT) == Status::MODE_PD_EXACT && static_cast<int>(control::Mode::SG) == Status::MODE_SG);

void copyOut(const Eigen::VectorXd& v, double* out) noexcept {
  const Eigen::Index n = std::min<Eigen::Index>(v.size(), kMax);
  for (Eigen::Index i = 0; i < n; ++i) out[i] = v[i];
  for (Eigen::Index i = n; i < kMax; ++i) out[i] = 0.0;
}

std::int32_t count32(std::int64_t n) noexcept { return static_cast<std::int32_t>(std::min<std::int64_t>(n, std::numeric_limits<std::int32_t>::max())); }
}  // namespace

control::JointState jointStateOf(const gravcomp_lcm::lcmt_joint_state& message) noexcept {
  // A count the message cannot hold is a wrong size: an empty view, which no chain accepts.
  const int n = message.num_joints >= 0 && message.num_joints <= kMax ? message.num_joints : 0;
  return control::JointState{message.utime, message.run_id, Eigen::Map<const Eigen::VectorXd>(message.position, n),
                             Eigen::Map<const Eigen::VectorXd>(message.velocity, n)};
}

void fillCommand(const control::Output& out, std::int64_t now_utime, gravcomp_lcm::lcmt_torque_command& command) noexcept {
  command.utime = now_utime;
  command.state_utime = out.state_utime;
  command.run_id = out.run_id;
  command.num_joints = static_cast<std::int32_t>(out.torque.size());
  copyOut(out.torque, command.torque);
}

void fillStatus(const control::Controller& controller, std::int64_t now_utime, Status& status) noexcept {
  const control::Output& out = controller.output();
  status.utime = now_utime;
  status.state_utime = out.state_utime;
  status.mode = static_cast<std::int8_t>(controller.config().mode);
  status.num_joints = controller.chain().size();
  copyOut(out.target, status.target);
  copyOut(out.position_error, status.position_error);
  copyOut(out.pd, status.pd);
  copyOut(out.sg, status.sg);
  copyOut(out.dg, status.dg);
  copyOut(out.exact, status.exact);
  copyOut(out.torque, status.total);
  for (int k = 0; k < 3; ++k) {
    status.gravity[k] = out.gravity[k];
    status.tool_position[k] = out.tool_position[k];
    status.tool_target[k] = out.tool_target[k];
  }
  status.sensor_age = out.sensor_age;
  status.flags = static_cast<std::int32_t>(out.flags);
  status.rejected_nan = count32(out.counters.non_finite_input);
  status.rejected_range = count32(out.counters.out_of_range);
  status.rejected_size = count32(out.counters.size_mismatch);
  status.rejected_time = count32(out.counters.bad_time);
  status.rejected_limits = count32(out.counters.beyond_limits);
  status.longest_plant_gap = out.longest_gap_us;
  copyOut(out.estimated_position, status.estimated_position);
  status.hold_pair = out.hold.pair <= 2147483647L ? static_cast<std::int32_t>(out.hold.pair) : -1;
  status.hold_side = static_cast<std::int8_t>(out.hold.side);
  status.payload_mass = out.payload_mass;
  for (int k = 0; k < 3; ++k) status.payload_com[k] = out.payload_com[k];
  // Infinity (undetermined) would not pass the log tools' finite check: a huge number says it.
  for (int k = 0; k < 4; ++k) status.payload_sigma[k] = std::isfinite(out.payload_sigma[k]) ? out.payload_sigma[k] : 1e300;
  status.payload_state = static_cast<std::int8_t>(out.payload_state);
}

}  // namespace gravcomp::controller
