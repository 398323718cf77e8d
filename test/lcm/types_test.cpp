// Every gravcomp_lcm type through the generated C++ code: encode, decode into a fresh object, compare
// every field; a truncated buffer must fail to decode (negative return), never crash.
#include <gravcomp_lcm/lcmt_accelerometer.hpp>
#include <gravcomp_lcm/lcmt_controller_status.hpp>
#include <gravcomp_lcm/lcmt_gyro.hpp>
#include <gravcomp_lcm/lcmt_joint_state.hpp>
#include <gravcomp_lcm/lcmt_plant_truth.hpp>
#include <gravcomp_lcm/lcmt_robot_description.hpp>
#include <gravcomp_lcm/lcmt_torque_command.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace gravcomp_lcm;

// Distinct values for every field: a counter, so no two fields (or array entries) agree.
struct Seq {
  std::int64_t k = 0;
  double real() {
    ++k;
    const double v = (k % 2 ? 1.0 : -1.0) * (0.123456789 + 1.0009765625 * static_cast<double>(k));
    return v;
  }
  std::int64_t i64() { return 1'000'000'007LL * (++k) + 0x1234'5678'9ABCLL; }
  std::int32_t i32() { return static_cast<std::int32_t>(1000 + 7 * (++k)); }
  std::int8_t i8() { return static_cast<std::int8_t>(3 + (++k) % 100); }
  template <std::size_t N>
  void fill(double (&a)[N]) {
    for (auto& x : a) x = real();
  }
};

template <std::size_t N>
void expectArray(const double (&a)[N], const double (&b)[N], const char* name) {
  for (std::size_t i = 0; i < N; ++i) EXPECT_EQ(a[i], b[i]) << name << "[" << i << "]";
}

template <class T>
std::vector<std::uint8_t> encode(const T& m) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  const int n = m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  EXPECT_EQ(n, static_cast<int>(buf.size()));
  return buf;
}

// Encodes `in`, decodes into `out` (a fresh object), checks the sizes, the re-encoding, and that
// every shorter prefix of the buffer fails to decode.
template <class T>
void roundTrip(const T& in, T& out) {
  const auto buf = encode(in);
  ASSERT_GT(buf.size(), 8u);
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  EXPECT_EQ(encode(out), buf);
  // Decoding at an offset inside a larger buffer.
  std::vector<std::uint8_t> shifted(buf.size() + 13, 0xAB);
  std::memcpy(shifted.data() + 5, buf.data(), buf.size());
  T again;
  EXPECT_EQ(again.decode(shifted.data(), 5, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  EXPECT_EQ(encode(again), buf);
  // Every truncation fails cleanly (into a copy of the exact bytes, so a read past the end is a
  // real overrun that sanitizers would see).
  for (std::size_t len = 0; len < buf.size(); ++len) {
    std::vector<std::uint8_t> cut(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(len));
    T t;
    EXPECT_LT(t.decode(cut.data(), 0, static_cast<int>(len)), 0) << T::getTypeName() << " truncated to " << len;
  }
  // A flipped fingerprint is refused.
  auto bad = buf;
  bad[3] ^= 0x40;
  T t;
  EXPECT_LT(t.decode(bad.data(), 0, static_cast<int>(bad.size())), 0);
}

TEST(LcmTypes, JointStateRoundTrip) {
  Seq s;
  lcmt_joint_state in{};
  in.utime = s.i64();
  in.num_joints = 7;
  s.fill(in.position);
  s.fill(in.velocity);
  s.fill(in.torque);
  lcmt_joint_state out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.num_joints, in.num_joints);
  expectArray(out.position, in.position, "position");
  expectArray(out.velocity, in.velocity, "velocity");
  expectArray(out.torque, in.torque, "torque");
  EXPECT_EQ(lcmt_joint_state::MAX_JOINTS, 16);
}

TEST(LcmTypes, AccelerometerRoundTrip) {
  Seq s;
  lcmt_accelerometer in{};
  in.utime = s.i64();
  in.sensor_id = s.i32();
  s.fill(in.specific_force);
  in.magnitude = s.real();
  lcmt_accelerometer out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.sensor_id, in.sensor_id);
  expectArray(out.specific_force, in.specific_force, "specific_force");
  EXPECT_EQ(out.magnitude, in.magnitude);
}

TEST(LcmTypes, GyroRoundTrip) {
  Seq s;
  lcmt_gyro in{};
  in.utime = s.i64();
  in.sensor_id = s.i32();
  s.fill(in.angular_velocity);
  lcmt_gyro out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.sensor_id, in.sensor_id);
  expectArray(out.angular_velocity, in.angular_velocity, "angular_velocity");
}

TEST(LcmTypes, TorqueCommandRoundTrip) {
  Seq s;
  lcmt_torque_command in{};
  in.utime = s.i64();
  in.state_utime = s.i64();
  in.num_joints = 3;
  s.fill(in.torque);
  lcmt_torque_command out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.state_utime, in.state_utime);
  EXPECT_EQ(out.num_joints, in.num_joints);
  expectArray(out.torque, in.torque, "torque");
}

TEST(LcmTypes, ControllerStatusRoundTrip) {
  Seq s;
  lcmt_controller_status in{};
  in.utime = s.i64();
  in.state_utime = s.i64();
  in.mode = lcmt_controller_status::MODE_PD_DG;
  in.num_joints = 16;
  s.fill(in.target);
  s.fill(in.position_error);
  s.fill(in.pd);
  s.fill(in.sg);
  s.fill(in.dg);
  s.fill(in.exact);
  s.fill(in.total);
  s.fill(in.gravity);
  in.sensor_age = s.real();
  s.fill(in.tool_position);
  s.fill(in.tool_target);
  in.flags = lcmt_controller_status::FLAG_NO_GYRO | lcmt_controller_status::FLAG_SATURATED;
  in.rejected_nan = s.i32();
  in.rejected_range = s.i32();
  in.rejected_size = s.i32();
  in.rejected_time = s.i32();
  in.longest_plant_gap = s.i64();
  s.fill(in.estimated_position);
  in.hold_pair = 12345;
  in.hold_side = -1;
  lcmt_controller_status out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.state_utime, in.state_utime);
  EXPECT_EQ(out.mode, in.mode);
  EXPECT_EQ(out.num_joints, in.num_joints);
  expectArray(out.target, in.target, "target");
  expectArray(out.position_error, in.position_error, "position_error");
  expectArray(out.pd, in.pd, "pd");
  expectArray(out.sg, in.sg, "sg");
  expectArray(out.dg, in.dg, "dg");
  expectArray(out.exact, in.exact, "exact");
  expectArray(out.total, in.total, "total");
  expectArray(out.gravity, in.gravity, "gravity");
  EXPECT_EQ(out.sensor_age, in.sensor_age);
  expectArray(out.tool_position, in.tool_position, "tool_position");
  expectArray(out.tool_target, in.tool_target, "tool_target");
  EXPECT_EQ(out.flags, in.flags);
  EXPECT_EQ(out.rejected_nan, in.rejected_nan);
  EXPECT_EQ(out.rejected_range, in.rejected_range);
  EXPECT_EQ(out.rejected_size, in.rejected_size);
  EXPECT_EQ(out.rejected_time, in.rejected_time);
  EXPECT_EQ(out.longest_plant_gap, in.longest_plant_gap);
  expectArray(out.estimated_position, in.estimated_position, "estimated_position");
  EXPECT_EQ(out.hold_pair, 12345);
  EXPECT_EQ(out.hold_side, -1);
  // The constants made it through lcm-gen.
  EXPECT_EQ(lcmt_controller_status::MODE_PD, 0);
  EXPECT_EQ(lcmt_controller_status::MODE_PD_EXACT, 4);
  EXPECT_EQ(lcmt_controller_status::FLAG_IK_LIMITED, 512);
}

TEST(LcmTypes, PlantTruthRoundTrip) {
  Seq s;
  lcmt_plant_truth in{};
  in.utime = s.i64();
  s.fill(in.base_position);
  s.fill(in.base_orientation);
  s.fill(in.base_linear_velocity);
  s.fill(in.base_angular_velocity);
  in.num_joints = 5;
  s.fill(in.hold_torque);
  s.fill(in.external_torque);
  s.fill(in.link_position);
  lcmt_plant_truth out{};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  expectArray(out.base_position, in.base_position, "base_position");
  expectArray(out.base_orientation, in.base_orientation, "base_orientation");
  expectArray(out.base_linear_velocity, in.base_linear_velocity, "base_linear_velocity");
  expectArray(out.base_angular_velocity, in.base_angular_velocity, "base_angular_velocity");
  EXPECT_EQ(out.num_joints, in.num_joints);
  expectArray(out.hold_torque, in.hold_torque, "hold_torque");
  expectArray(out.external_torque, in.external_torque, "external_torque");
  expectArray(out.link_position, in.link_position, "link_position");
}

TEST(LcmTypes, RobotDescriptionRoundTrip) {
  Seq s;
  lcmt_robot_description in;
  in.utime = s.i64();
  in.robot_name = "raven_ii_gold \"left\" arm";
  in.base_frame = "base_B (z up)";
  in.num_joints = 4;
  in.joint_names = {"shoulder", "elbow", "", "insertion_d3_with_a_rather_long_name"};
  lcmt_robot_description out;
  out.robot_name = "stale";
  out.joint_names = {"stale", "stale", "stale", "stale", "stale", "stale"};
  roundTrip(in, out);
  EXPECT_EQ(out.utime, in.utime);
  EXPECT_EQ(out.robot_name, in.robot_name);
  EXPECT_EQ(out.base_frame, in.base_frame);
  EXPECT_EQ(out.num_joints, in.num_joints);
  EXPECT_EQ(out.joint_names, in.joint_names);
}

TEST(LcmTypes, FingerprintsDifferAndCrossDecodingFails) {
  const std::int64_t hashes[] = {lcmt_joint_state::getHash(),     lcmt_accelerometer::getHash(),
                                 lcmt_gyro::getHash(),            lcmt_torque_command::getHash(),
                                 lcmt_controller_status::getHash(), lcmt_plant_truth::getHash(),
                                 lcmt_robot_description::getHash()};
  EXPECT_EQ(std::set<std::int64_t>(std::begin(hashes), std::end(hashes)).size(), std::size(hashes));
  lcmt_torque_command cmd{};
  cmd.num_joints = 3;
  const auto buf = encode(cmd);
  lcmt_joint_state js{};
  EXPECT_LT(js.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);
}

}  // namespace

namespace {
// LCM decodes a double through an int64_t pointer to it; optimized under strict aliasing, a
// decode into a freshly zeroed message read every double back as 0. The generated types' target
// turns that assumption off (lcmtypes/CMakeLists.txt): this is the case that failed.
TEST(LcmTypes, DoublesDecodeIntoAFreshMessageOptimized) {
  gravcomp_lcm::lcmt_controller_status sent{};
  sent.num_joints = 3;
  sent.target[0] = 0.5;
  sent.total[2] = 3.0;
  sent.payload_mass = 0.25;
  sent.payload_state = gravcomp_lcm::lcmt_controller_status::PAYLOAD_APPLIED;
  std::vector<unsigned char> bytes(static_cast<std::size_t>(sent.getEncodedSize()));
  ASSERT_EQ(sent.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  gravcomp_lcm::lcmt_controller_status got{};
  ASSERT_EQ(got.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(got.target[0], 0.5);
  EXPECT_EQ(got.total[2], 3.0);
  EXPECT_EQ(got.payload_mass, 0.25);
  EXPECT_EQ(got.payload_state, gravcomp_lcm::lcmt_controller_status::PAYLOAD_APPLIED);
}
}  // namespace
