// Fuzz target: LCM message decoders feeding gravcomp::control, as gravcomp-controller does. The
// input is a sequence of records: one byte saying which message, two bytes of length, then that
// many bytes to decode (joint state, accelerometer, gyro), plus a tick clock that moves with each
// record. Whatever arrives, every command is finite and within the torque limits.
#include <cstdint>
#include <cstdlib>

#include "gravcomp/control.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "lcm_adapter.hpp"

namespace {
gravcomp::control::ControllerConfig configFor(std::uint8_t mode_byte) {
  gravcomp::control::ControllerConfig config;
  config.mode = static_cast<gravcomp::control::Mode>(mode_byte % 6);
  gravcomp::control::ravenJointGains(config.kp, config.kd);
  config.target.home = gravcomp::raven::home();
  config.target.kind = gravcomp::control::TargetConfig::Kind::JointSine;
  config.target.sine_amplitude = Eigen::Vector3d(0.1, 0.1, 0.01);
  config.accel.lowpass_hz = (mode_byte & 8) ? 10.0 : 0.0;
  return config;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gravcomp::Chain<double, gravcomp::Dynamic> arm(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  if (size < 1) return 0;
  gravcomp::control::Controller controller(arm, configFor(data[0]));
  std::int64_t now = 0;
  gravcomp_lcm::lcmt_joint_state state{};
  gravcomp_lcm::lcmt_accelerometer accel{};
  gravcomp_lcm::lcmt_gyro gyro{};
  for (std::size_t at = 1; at + 3 <= size;) {
    const std::uint8_t kind = data[at];
    const std::size_t length = std::min<std::size_t>(size - at - 3, std::size_t{data[at + 1]} << 8 | data[at + 2]);
    const std::uint8_t* body = data + at + 3;
    at += 3 + length;
    now += 100 * (kind >> 2);
    const int n = static_cast<int>(length);
    switch (kind & 3) {
      case 0:
        if (state.decode(body, 0, n) == n) {
          const auto view = gravcomp::controller::jointStateOf(state);
          if (controller.screen(view) != gravcomp::control::TickVerdict::Commanded) break;
          if (gravcomp::control::commands(controller.tick(view, now))) {
            const Eigen::VectorXd& tau = controller.output().torque;
            if (!tau.allFinite() || (tau.cwiseAbs().array() > controller.config().max_torque.array()).any()) std::abort();
          }
        } else {
          controller.countUndecodable();
        }
        break;
      case 1:
        if (accel.decode(body, 0, n) == n) (void)controller.offerAccelerometer(accel.utime, Eigen::Map<const Eigen::Vector3d>(accel.specific_force));
        break;
      case 2:
        if (gyro.decode(body, 0, n) == n) (void)controller.offerGyro(gyro.utime, Eigen::Map<const Eigen::Vector3d>(gyro.angular_velocity));
        break;
      default: controller.reportGap(static_cast<std::int64_t>(length) * 1000); break;
    }
  }
  return 0;
}
