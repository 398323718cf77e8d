// sensor.hpp: the sign of the accelerometer reading (g_B = R_BS * (-f_S)), URDF roll-pitch-yaw and
// the plausibility check a controller runs on every reading.

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rotX(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d rotY(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d rotZ(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

// At rest on a level table an accelerometer reads +9.81 up; the apparent gravity points down.
TEST(Sensor, LevelSensorGivesGravityDown) {
  const Eigen::Vector3d g = gravcomp::apparentGravity<double>(Eigen::Vector3d(0, 0, 9.81), Eigen::Matrix3d::Identity());
  EXPECT_EQ(g, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(gravcomp::levelGravity(), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(gravcomp::levelGravity(9.8), Eigen::Vector3d(0, 0, -9.8));
  EXPECT_EQ(gravcomp::levelGravity<float>(), Eigen::Vector3f(0, 0, -9.81f));
}

// A sensor mounted upside down (half turn about x) on a level base reads -9.81 along its own z;
// expressed in B the apparent gravity still points down.
TEST(Sensor, UpsideDownSensor) {
  const Eigen::Matrix3d r_bs = rotX(kPi);
  const Eigen::Vector3d f_s = r_bs.transpose() * Eigen::Vector3d(0, 0, 9.81);
  EXPECT_NEAR(f_s.z(), -9.81, 1e-12);
  EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::apparentGravity(f_s, r_bs), Eigen::Vector3d(0, 0, -9.81), 1e-14));
}

TEST(Sensor, ApparentGravityIsRotatedNegatedReading) {
  gravcomp_test::RandomChainGenerator random(3000);
  for (int k = 0; k < 50; ++k) {
    SCOPED_TRACE(::testing::Message() << "seed 3000, draw " << k);
    const Eigen::Matrix3d r = random.rotation();
    const Eigen::Vector3d f = random.vector(20.0);
    const Eigen::Vector3d g = gravcomp::apparentGravity(f, r);
    for (int row = 0; row < 3; ++row)
      EXPECT_NEAR(g[row], -(r(row, 0) * f[0] + r(row, 1) * f[1] + r(row, 2) * f[2]), 1e-12);
  }
}

// A base tilted by R_WB, at rest, sensor aligned with the base: the reading is R_WB^T (0, 0, 9.81),
// and G(q, apparentGravity(reading)) equals the compensation of the same robot placed tilted in the
// world under (0, 0, -9.81), computed from the test's own kinematics.
TEST(Sensor, TiltedBaseEndToEnd) {
  for (std::uint64_t seed = 3100; seed < 3110; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    gravcomp_test::RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(6);
    const Eigen::Matrix3d r_wb = rotX(random.uniform(-0.5, 0.5)) * rotY(random.uniform(-0.5, 0.5));
    const Eigen::Vector3d reading = r_wb.transpose() * Eigen::Vector3d(0, 0, 9.81);
    const Eigen::VectorXd q = random.jointPositions(spec);

    const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
    Eigen::VectorXd tau(6);
    ASSERT_EQ(gravcomp::compensation(chain, ws, q, gravcomp::apparentGravity<double>(reading, Eigen::Matrix3d::Identity()), tau),
              gravcomp::Status::Ok);

    gravcomp::ChainSpec in_world = spec;
    in_world.joints[0].rotation = r_wb * spec.joints[0].rotation;
    in_world.joints[0].position = r_wb * spec.joints[0].position;
    const Eigen::VectorXd reference = gravcomp_test::seedCompensation<double>(in_world, q, Eigen::Vector3d(0, 0, -9.81));
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, reference, 1e-12));
  }
}

// URDF rpy: fixed axes x, then y, then z: R = Rz(yaw) Ry(pitch) Rx(roll).
TEST(Sensor, RotationFromRpyMatchesElementaryRotations) {
  gravcomp_test::RandomChainGenerator random(3200);
  for (int k = 0; k < 50; ++k) {
    const double roll = random.uniform(-kPi, kPi), pitch = random.uniform(-kPi / 2, kPi / 2), yaw = random.uniform(-kPi, kPi);
    SCOPED_TRACE(::testing::Message() << "seed 3200, rpy " << roll << " " << pitch << " " << yaw);
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy(roll, pitch, yaw),
                                             rotZ(yaw) * rotY(pitch) * rotX(roll), 1e-14));
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy<float>(float(roll), float(pitch), float(yaw)),
                                             rotZ(yaw) * rotY(pitch) * rotX(roll), 1e-6));
  }
  // Each angle alone, by its sign: a quarter roll takes y to z.
  EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy(kPi / 2, 0.0, 0.0) * Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy(0.0, kPi / 2, 0.0) * Eigen::Vector3d::UnitZ(),
                                           Eigen::Vector3d::UnitX(), 1e-15));
  EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy(0.0, 0.0, kPi / 2) * Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(), 1e-15));
}

TEST(Sensor, PlausibleSpecificForce) {
  const double range = 2 * 9.81;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(0, 0, 9.81), range));
  EXPECT_TRUE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(-0.999 * range, 0.999 * range, 0), range));
  // At the range the sensor has clipped: saturated, not usable.
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(0, range, 9.81), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(-range, 0, 0), range));
  EXPECT_TRUE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(Eigen::Vector3d::Zero()), range));  // free fall
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(nan, 0, 9.81), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(0, 0, inf), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(0, -inf, 9.81), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(0, 0, 20.0), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3d(-19.7, 0, 0), range));
  EXPECT_FALSE(gravcomp::plausibleSpecificForce(Eigen::Vector3f(0, 0, std::numeric_limits<float>::quiet_NaN()), 19.62f));
  EXPECT_TRUE(gravcomp::plausibleSpecificForce(Eigen::Vector3f(0, 0, 9.81f), 19.62f));
}

}  // namespace

TEST(Sensor, RpyFromRotationInvertsRotationFromRpy) {
  gravcomp_test::RandomChainGenerator random(404);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix3d r = k < 4 ? gravcomp::rotationFromRpy(0.3 * k, (k % 2 ? 1 : -1) * M_PI / 2, 0.7) : random.rotation();
    const Eigen::Vector3d rpy = gravcomp::rpyFromRotation(r);
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]), r, 1e-9)) << k;
    EXPECT_LE(std::abs(rpy[1]), M_PI / 2 + 1e-12);
  }
}
