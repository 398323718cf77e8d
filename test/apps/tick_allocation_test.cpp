// Proof that gravcomp-controller's per-message path allocates nothing after start-up: bytes in
// (decode into persistent messages) -> sensor readings offered, the joint state ticked by
// gravcomp::control -> the adapter -> bytes out (encode into preallocated buffers). A counting global operator new sees every allocation of this
// program; it is armed only around the ticks.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "gravcomp/control.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "lcm_adapter.hpp"


namespace {
using namespace gravcomp::control;
using gravcomp::controller::fillCommand;
using gravcomp::controller::fillStatus;
using gravcomp::controller::jointStateOf;

using Armed = gravcomp::testing::AllocationWatch;

template <typename Message>
std::vector<unsigned char> bytesOf(const Message& m) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

TEST(TickAllocation, TheCounterSeesAllocations) {
  EXPECT_TRUE(gravcomp::testing::countsAllocations());
}

// Every mode and target is the library's own test (test/control); here, the message path with
// the mode and target that use the most of it, as measured and with the elastic estimate.
void decodeTickEncodeAllocatesNothing(bool elastic) {
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  ControllerConfig config;
  config.mode = Mode::PD_EXACT;
  ravenJointGains(config.kp, config.kd);
  config.target.home = gravcomp::raven::home();
  config.target.kind = TargetConfig::Kind::Cartesian;
  config.accel.lowpass_hz = 10.0;
  if (elastic) {
    config.transmission = gravcomp::raven::motorTransmission();
    config.cable_stiffness = gravcomp::raven::cableStiffness();
    config.joint_estimate = ControllerConfig::JointEstimate::Elastic;
    config.gravity_at = ControllerConfig::GravityAt::Desired;
  }
  Controller controller(chain, config);

  // Incoming bytes, prepared before arming.
  std::vector<std::vector<unsigned char>> states, accels, gyros;
  for (int k = 0; k < 50; ++k) {
    gravcomp_lcm::lcmt_joint_state s{};
    s.utime = k * 1000;
    s.num_joints = 3;
    for (int i = 0; i < 3; ++i) s.position[i] = gravcomp::raven::home()[i] + 0.001 * k;
    states.push_back(bytesOf(s));
    gravcomp_lcm::lcmt_accelerometer a{};
    a.utime = k * 1000;
    a.specific_force[1] = 0.5;
    a.specific_force[2] = 9.8;
    if (k == 7) a.specific_force[0] = std::nan("");  // a rejected reading on the way
    accels.push_back(bytesOf(a));
    gravcomp_lcm::lcmt_gyro g{};
    g.utime = k * 1000;
    g.angular_velocity[0] = 0.01 * k;
    gyros.push_back(bytesOf(g));
  }
  gravcomp_lcm::lcmt_joint_state state{};
  gravcomp_lcm::lcmt_accelerometer accel{};
  gravcomp_lcm::lcmt_gyro gyro{};
  gravcomp_lcm::lcmt_torque_command command{};
  gravcomp_lcm::lcmt_controller_status status{};
  std::vector<unsigned char> command_bytes(static_cast<std::size_t>(command.getEncodedSize()));
  std::vector<unsigned char> status_bytes(static_cast<std::size_t>(status.getEncodedSize()));
  long encoded = 0, answered = 0;
  gravcomp::testing::AllocationCounts counts;
  {
    Armed armed;
    for (std::size_t k = 0; k < states.size(); ++k) {
      // As LCM's handler does: sensors decoded and offered, then the state decoded and answered.
      accel.decode(accels[k].data(), 0, static_cast<int>(accels[k].size()));
      (void)controller.offerAccelerometer(accel.utime, Eigen::Map<const Eigen::Vector3d>(accel.specific_force));
      gyro.decode(gyros[k].data(), 0, static_cast<int>(gyros[k].size()));
      (void)controller.offerGyro(gyro.utime, Eigen::Map<const Eigen::Vector3d>(gyro.angular_velocity));
      state.decode(states[k].data(), 0, static_cast<int>(states[k].size()));
      if (commands(controller.tick(jointStateOf(state), state.utime))) {
        fillCommand(controller.output(), static_cast<std::int64_t>(k), command);
        encoded += command.encode(command_bytes.data(), 0, static_cast<int>(command_bytes.size()));
        ++answered;
      }
      fillStatus(controller, static_cast<std::int64_t>(k), status);
      encoded += status.encode(status_bytes.data(), 0, static_cast<int>(status_bytes.size()));
    }
    counts = armed.stop();
  }
  EXPECT_EQ(counts.total(), 0) << counts.news << " new, " << counts.mallocs << " malloc";
  EXPECT_EQ(controller.ticks(), 50);
  EXPECT_EQ(answered, 50) << "every state answered, the one after the rejected reading too";
  EXPECT_EQ(encoded, static_cast<long>(answered * command_bytes.size() + 50 * status_bytes.size())) << "every message encoded whole";
  EXPECT_EQ(status.rejected_nan, 1);
  if (elastic) {
    EXPECT_EQ(controller.output().flags & gravcomp::control::flag::kEstimateFailed, 0u);
  }
}

TEST(TickAllocation, DecodeTickEncodeAllocatesNothing) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  decodeTickEncodeAllocatesNothing(false);
}

TEST(TickAllocation, WithTheElasticEstimateAndGravityAtTheTargetToo) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  decodeTickEncodeAllocatesNothing(true);
}
}  // namespace
