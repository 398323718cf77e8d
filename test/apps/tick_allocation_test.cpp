// Proof that the controller's per-tick path allocates nothing after start-up: bytes in (decode
// into persistent messages) -> the lock-free hand-off -> compensation + PD -> bytes out (encode
// into preallocated buffers). A counting global operator new sees every allocation of this
// program; it is armed only around the ticks.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "controller.hpp"
#include "gains.hpp"
#include "gravcomp/gravcomp.hpp"
#include "latest_value.hpp"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {
using namespace gravcomp::controller;

struct Armed {
  Armed() { g_allocations = 0; g_armed = true; }
  ~Armed() { g_armed = false; }
};

template <typename Message>
std::vector<unsigned char> bytesOf(const Message& m) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

TEST(TickAllocation, TheCounterSeesAllocations) {
  {
    Armed armed;
    std::vector<int> v(100);
    v[3] = 1;
  }
  EXPECT_GT(g_allocations.load(), 0);
}

TEST(TickAllocation, DecodeTickEncodeAllocatesNothing) {
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::PD_EXACT}) {
    for (auto kind : {TargetConfig::Kind::Hold, TargetConfig::Kind::Cartesian, TargetConfig::Kind::JointSine}) {
      SCOPED_TRACE(modeName(mode));
      ControllerConfig config;
      config.mode = mode;
      ravenJointGains(config.kp, config.kd);
      config.target.home = gravcomp::raven::home();
      config.target.kind = kind;
      config.target.sine_amplitude = Eigen::Vector3d(0.1, 0.1, 0.01);
      config.accel.lowpass_hz = 10.0;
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
      LatestValue<gravcomp_lcm::lcmt_joint_state> state_box;
      LatestValue<gravcomp_lcm::lcmt_accelerometer> accel_box;
      LatestValue<gravcomp_lcm::lcmt_gyro> gyro_box;
      gravcomp_lcm::lcmt_joint_state state{};
      gravcomp_lcm::lcmt_accelerometer accel{};
      gravcomp_lcm::lcmt_gyro gyro{};
      gravcomp_lcm::lcmt_torque_command command{};
      gravcomp_lcm::lcmt_controller_status status{};
      std::vector<unsigned char> command_bytes(static_cast<std::size_t>(command.getEncodedSize()));
      std::vector<unsigned char> status_bytes(static_cast<std::size_t>(status.getEncodedSize()));
      long encoded = 0;
      {
        Armed armed;
        for (std::size_t k = 0; k < states.size(); ++k) {
          // The LCM thread's side: decode into the hand-off slots.
          state_box.writeSlot().decode(states[k].data(), 0, static_cast<int>(states[k].size()));
          state_box.commit();
          accel_box.writeSlot().decode(accels[k].data(), 0, static_cast<int>(accels[k].size()));
          accel_box.commit();
          gyro_box.writeSlot().decode(gyros[k].data(), 0, static_cast<int>(gyros[k].size()));
          gyro_box.commit();
          // The control thread's side.
          if (accel_box.take(accel)) controller.onAccelerometer(accel);
          if (gyro_box.take(gyro)) controller.onGyro(gyro);
          if (!state_box.take(state)) continue;
          if (controller.tick(state, static_cast<std::int64_t>(k), command, status)) {
            encoded += command.encode(command_bytes.data(), 0, static_cast<int>(command_bytes.size()));
          }
          encoded += status.encode(status_bytes.data(), 0, static_cast<int>(status_bytes.size()));
        }
      }
      EXPECT_EQ(g_allocations.load(), 0);
      EXPECT_EQ(controller.ticks(), 50);
      EXPECT_GT(encoded, 0);
      EXPECT_EQ(status.rejected_nan, 1);
    }
  }
}
}  // namespace
