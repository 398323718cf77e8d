// The harness's accelerometer, gyro and base pose against hand kinematics of each motion.
#include <cmath>

#include <gtest/gtest.h>

#include "gravcomp/sensor.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace {
using gravcomp::simbody::parseMotion;
using gravcomp::simbody::SensorMount;
using gravcomp::simbody::SimbodyArm;

const std::string kRaven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
constexpr double kG = 9.81, kDeg = M_PI / 180.0;

SensorMount mountAt(const Eigen::Vector3d& p, double r, double pi, double y) {
  SensorMount m;
  m.position = p;
  m.rotation = gravcomp::rotationFromRpy(r, pi, y);
  return m;
}

TEST(HarnessSensor, AtRestReadsOneGUpInTheSensorFrame) {
  SimbodyArm arm(kRaven, parseMotion("still"));
  const SensorMount mount = mountAt({0.1, 0.2, -0.3}, 0.3, -0.2, 1.1);
  const auto reading = arm.sensor(1.0, mount);
  EXPECT_TRUE(reading.specific_force.isApprox(mount.rotation.transpose() * Eigen::Vector3d(0, 0, kG), 1e-14));
  EXPECT_LT(reading.angular_velocity.norm(), 1e-15);
  EXPECT_LT(reading.angular_acceleration.norm(), 1e-15);
}

TEST(HarnessSensor, TiltTurnsTheReadingAndThePose) {
  SimbodyArm arm(kRaven, parseMotion("tilt axis=x deg=20"));
  const auto reading = arm.sensor(0.0, SensorMount{});
  EXPECT_NEAR(reading.specific_force.y(), kG * std::sin(20 * kDeg), 1e-12);
  EXPECT_NEAR(reading.specific_force.z(), kG * std::cos(20 * kDeg), 1e-12);
  const auto base = arm.base(0.0);
  EXPECT_NEAR(std::acos(base.pose.linear()(1, 1)), 20 * kDeg, 1e-12);
  EXPECT_NEAR(base.pose.linear()(2, 1), std::sin(20 * kDeg), 1e-12);  // y axis turned up about x
}

TEST(HarnessSensor, TranslationsReadAccelerationMinusGravity) {
  SimbodyArm elevator(kRaven, parseMotion("elevator accel=1.5 accel_time=2 cruise=4"));
  EXPECT_NEAR(elevator.sensor(1.0, SensorMount{}).specific_force.z(), kG + 1.5, 1e-12);
  EXPECT_NEAR(elevator.sensor(4.0, SensorMount{}).specific_force.z(), kG, 1e-12);
  EXPECT_NEAR(elevator.sensor(7.0, SensorMount{}).specific_force.z(), kG - 1.5, 1e-12);
  SimbodyArm flight(kRaven, parseMotion("parabolic"));
  EXPECT_NEAR(flight.sensor(30.0, SensorMount{}).specific_force.z(), 0.0, 1e-12);
  EXPECT_NEAR(flight.sensor(10.0, SensorMount{}).specific_force.z(), 1.8 * kG, 1e-12);
  SimbodyArm car(kRaven, parseMotion("vehicle axis=y accel=3 accel_time=4 cruise=3 brake=6"));
  EXPECT_TRUE(car.sensor(2.0, SensorMount{}).specific_force.isApprox(Eigen::Vector3d(0, 3, kG), 1e-12));
  EXPECT_TRUE(car.sensor(8.0, SensorMount{}).specific_force.isApprox(Eigen::Vector3d(0, -6, kG), 1e-12));
  EXPECT_NEAR(car.base(20.0).linear_velocity.norm(), 0.0, 1e-12);
}

TEST(HarnessSensor, TurningShowsCentripetalAccelerationAndYawRate) {
  const double rate = 0.4, radius = 6.0;
  SimbodyArm arm(kRaven, parseMotion("turn rate=0.4 radius=6"));
  for (double t : {0.0, 2.0, 5.5}) {
    const auto reading = arm.sensor(t, SensorMount{});
    // The base origin circles the pivot, which stays at +y radius in the base frame.
    EXPECT_TRUE(reading.specific_force.isApprox(Eigen::Vector3d(0, rate * rate * radius, kG), 1e-12)) << t;
    EXPECT_TRUE(reading.angular_velocity.isApprox(Eigen::Vector3d(0, 0, rate), 1e-12)) << t;
  }
}

TEST(HarnessSensor, RockingGyroFollowsTheAngle) {
  SimbodyArm arm(kRaven, parseMotion("rock axis=x min=10 max=20 freq=1"));
  const double amplitude = 5 * kDeg, w = 2 * M_PI;
  const SensorMount mount = mountAt({0, 0, 0}, 0.0, 0.0, M_PI / 2);  // sensor x = base y
  for (double t : {0.1, 0.4, 0.9}) {
    const auto reading = arm.sensor(t, mount);
    const Eigen::Vector3d rate_base = mount.rotation * reading.angular_velocity;
    const Eigen::Vector3d accel_base = mount.rotation * reading.angular_acceleration;
    EXPECT_NEAR(rate_base.x(), amplitude * w * std::cos(w * t), 1e-12);
    EXPECT_NEAR(accel_base.x(), -amplitude * w * w * std::sin(w * t), 1e-12);
    EXPECT_NEAR(rate_base.tail<2>().norm(), 0.0, 1e-12);
  }
}

TEST(HarnessSensor, LeverArmAddsTangentialAndCentripetalTerms) {
  // Rocking about x through the origin; a sensor at p reads f_0 + alpha x p + w x (w x p) (base frame).
  SimbodyArm arm(kRaven, parseMotion("rock axis=x min=-10 max=10 freq=0.5"));
  const Eigen::Vector3d p(0.3, -0.2, 0.4);
  for (double t : {0.2, 0.7}) {
    const auto origin = arm.sensor(t, SensorMount{});
    SensorMount mount;
    mount.position = p;
    const auto offset = arm.sensor(t, mount);
    const Eigen::Vector3d& w = origin.angular_velocity;
    const Eigen::Vector3d& alpha = origin.angular_acceleration;
    const Eigen::Vector3d expected = origin.specific_force + alpha.cross(p) + w.cross(w.cross(p));
    EXPECT_TRUE(offset.specific_force.isApprox(expected, 1e-12)) << t;
  }
}
}  // namespace
