// exactCompensation(): the hold torque on a base that rotates. Closed forms for one link (the
// angular-acceleration, centripetal and gyroscopic terms, revolute and prismatic), the reduction to G(q, -f)
// without rotation, the sensor's lever arm, and every error path.

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "torque_compare.hpp"

namespace {
using gravcomp::BaseSensorReadings;
using gravcomp::Status;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;
using Workspace = gravcomp::Workspace<double, gravcomp::Dynamic>;

// One joint at the base origin, about or along `axis`; the link's COM at `com`, inertia `inertia`.
DynChain oneLink(gravcomp::JointType type, const Eigen::Vector3d& axis, double mass, const Eigen::Vector3d& com,
                 const Eigen::Matrix3d& inertia) {
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec joint;
  joint.name = "j";
  joint.link_name = "l";
  joint.type = type;
  joint.axis = axis;
  joint.link.mass = mass;
  joint.link.com = com;
  joint.link.inertia = inertia;
  spec.joints.push_back(joint);
  return DynChain(spec);
}

double exactOne(const DynChain& chain, double q, const BaseSensorReadings<double>& base) {
  Workspace ws(chain);
  Eigen::VectorXd tau(1);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, Eigen::VectorXd::Constant(1, q), base, tau), Status::Ok);
  return tau[0];
}

TEST(ExactCompensation, AngularAccelerationAboutTheJointNeedsTheInertiaAboutTheAxis) {
  // A link turning with the base about the joint's z axis: tau = (Izz + m r^2) alpha, in free fall.
  const double m = 2.0, r = 0.3, izz = 0.05;
  const DynChain chain = oneLink(gravcomp::JointType::Revolute, Eigen::Vector3d::UnitZ(), m, Eigen::Vector3d(r, 0, 0),
                                 Eigen::Vector3d(0.02, 0.04, izz).asDiagonal());
  BaseSensorReadings<double> base;
  base.specific_force.setZero();
  base.angular_acceleration = Eigen::Vector3d(0, 0, 1.7);
  for (double q : {0.0, 0.8, -2.1}) EXPECT_NEAR(exactOne(chain, q, base), (izz + m * r * r) * 1.7, 1e-13) << q;
}

TEST(ExactCompensation, SpinningAboutTheJointAxisNeedsNoTorque) {
  // Centripetal force points at the axis; a principal axis along z adds no gyroscopic moment.
  const DynChain chain = oneLink(gravcomp::JointType::Revolute, Eigen::Vector3d::UnitZ(), 1.5, Eigen::Vector3d(0.4, 0.1, 0.2),
                                 Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal());
  BaseSensorReadings<double> base;
  base.specific_force.setZero();
  base.angular_velocity = Eigen::Vector3d(0, 0, 3.0);
  EXPECT_NEAR(exactOne(chain, 0.6, base), 0.0, 1e-13);
}

// Euler's equations: a rigid body turning with angular velocity w and acceleration alpha needs the
// moment M = I alpha + w x (I w), which in its principal axes (moments A, B, C) reads
//   M_1 = A alpha_1 + (C - B) w_2 w_3,  M_2 = B alpha_2 + (A - C) w_3 w_1,  M_3 = C alpha_3 + (B - A) w_1 w_2.
// With the centre of mass on the joint's origin and no specific force nothing else loads the joint.
//
// Principal axes along J's: the base spins about its x at W, the link is turned by q about z, so
// in the link w = (W cos q, -W sin q, 0) and the joint holds M_3 = -(B - A) W^2 sin(2q) / 2:
// the gyroscopic term alone, zero only where x or y is along w.
TEST(ExactCompensation, ABodyTurningAboutANonPrincipalAxisNeedsTheGyroscopicMoment) {
  const double a = 0.01, b = 0.03, c = 0.035, spin = 4.0;
  const DynChain chain = oneLink(gravcomp::JointType::Revolute, Eigen::Vector3d::UnitZ(), 1.2, Eigen::Vector3d::Zero(),
                                 Eigen::Vector3d(a, b, c).asDiagonal());
  BaseSensorReadings<double> base;
  base.specific_force.setZero();
  base.angular_velocity = Eigen::Vector3d(spin, 0, 0);
  for (double q : {0.3, M_PI / 4, 1.1, -2.0})
    EXPECT_NEAR(exactOne(chain, q, base), -(b - a) * spin * spin * std::sin(2 * q) / 2, 1e-14) << q;
  EXPECT_NEAR(exactOne(chain, 0.0, base), 0.0, 1e-15) << "about a principal axis the term vanishes";
}

// Principal axes turned away from J's by P (I_J = P diag(A, B, C) P^T), any w and alpha on the
// base: the moment from the component form above in the principal axes, taken back to J.
TEST(ExactCompensation, EulersEquationsInThePrincipalAxesGiveTheHoldTorque) {
  const double a = 0.02, b = 0.05, c = 0.06;
  const Eigen::Matrix3d p = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const DynChain chain = oneLink(gravcomp::JointType::Revolute, Eigen::Vector3d::UnitZ(), 0.9, Eigen::Vector3d::Zero(),
                                 p * Eigen::Vector3d(a, b, c).asDiagonal() * p.transpose());
  BaseSensorReadings<double> base;
  base.specific_force = Eigen::Vector3d(0.3, -0.2, 9.81);  // through the centre of mass: no moment
  base.angular_velocity = Eigen::Vector3d(1.5, -2.5, 0.8);
  base.angular_acceleration = Eigen::Vector3d(-0.6, 0.9, 1.4);
  for (double q : {0.0, 0.9, -2.4}) {
    const Eigen::Matrix3d to_link = Eigen::AngleAxisd(-q, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // R_JB
    const Eigen::Vector3d w = p.transpose() * to_link * base.angular_velocity;
    const Eigen::Vector3d alpha = p.transpose() * to_link * base.angular_acceleration;
    const Eigen::Vector3d moment(a * alpha[0] + (c - b) * w[1] * w[2], b * alpha[1] + (a - c) * w[2] * w[0],
                                 c * alpha[2] + (b - a) * w[0] * w[1]);
    EXPECT_NEAR(exactOne(chain, q, base), (p * moment).z(), 1e-14) << q;
  }
}

TEST(ExactCompensation, APrismaticJointHoldsTheCentripetalForce) {
  // Sliding along x on a base spinning about z at w: the link needs -m w^2 (q + c_x) along x.
  const double m = 3.0, cx = 0.25, w = 2.0;
  const DynChain chain = oneLink(gravcomp::JointType::Prismatic, Eigen::Vector3d::UnitX(), m, Eigen::Vector3d(cx, 0, 0),
                                 Eigen::Matrix3d::Identity() * 0.01);
  BaseSensorReadings<double> base;
  base.specific_force.setZero();
  base.angular_velocity = Eigen::Vector3d(0, 0, w);
  for (double q : {0.0, 0.5, -0.2}) EXPECT_NEAR(exactOne(chain, q, base), -m * w * w * (q + cx), 1e-12) << q;
}

TEST(ExactCompensation, TheSensorsLeverArmIsAccountedFor) {
  // The same spin read by an accelerometer 0.5 m out along x: it feels -w^2 * 0.5 there, which is
  // not the base origin's specific force. The hold torque must not change.
  const double m = 3.0, cx = 0.25, w = 2.0;
  const DynChain chain = oneLink(gravcomp::JointType::Prismatic, Eigen::Vector3d::UnitX(), m, Eigen::Vector3d(cx, 0, 0),
                                 Eigen::Matrix3d::Identity() * 0.01);
  BaseSensorReadings<double> base;
  base.angular_velocity = Eigen::Vector3d(0, 0, w);
  base.sensor_position = Eigen::Vector3d(0.5, 0, 0);
  base.specific_force = Eigen::Vector3d(-w * w * 0.5, 0, 0);
  EXPECT_NEAR(exactOne(chain, 0.1, base), -m * w * w * (0.1 + cx), 1e-12);
}

TEST(ExactCompensation, WithoutRotationItIsTheCompensation) {
  gravcomp_test::RandomChainGenerator random(7301);
  for (int n : {1, 3, 7, 15}) {
    const gravcomp::ChainSpec spec = random.chain(n);
    const DynChain chain(spec);
    Workspace ws(chain);
    Eigen::VectorXd exact(n), g(n);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = random.jointPositions(spec);
      BaseSensorReadings<double> base;
      base.specific_force = random.vector(20.0);
      base.sensor_position = random.vector(1.0);  // irrelevant without rotation
      ASSERT_EQ(gravcomp::exactCompensation(chain, ws, q, base, exact), Status::Ok);
      ASSERT_EQ(gravcomp::compensation(chain, ws, q, Eigen::Vector3d(-base.specific_force), g), Status::Ok);
      EXPECT_TRUE(gravcomp_test::torquesAgree(exact, g, 1e-12)) << "n = " << n;
    }
  }
}

TEST(ExactCompensation, BadInputsZeroTheTorquesAndSayWhy) {
  gravcomp_test::RandomChainGenerator random(7302);
  const DynChain chain(random.chain(4));
  Workspace ws(chain);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(4, 0.3);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(4, 7.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  Eigen::VectorXd short_q(3);
  short_q.setZero();
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, short_q, BaseSensorReadings<double>{}, tau), Status::SizeMismatch);
  EXPECT_TRUE(tau.isZero(0.0));
  Eigen::VectorXd short_tau = Eigen::VectorXd::Constant(3, 7.0);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, q, BaseSensorReadings<double>{}, short_tau), Status::SizeMismatch);

  const auto expectNonFinite = [&](const BaseSensorReadings<double>& base, const Eigen::VectorXd& at, const char* what) {
    tau.setConstant(7.0);
    EXPECT_EQ(gravcomp::exactCompensation(chain, ws, at, base, tau), Status::NonFiniteInput) << what;
    EXPECT_TRUE(tau.isZero(0.0)) << what;
  };
  Eigen::VectorXd nan_q = q;
  nan_q[2] = nan;
  expectNonFinite(BaseSensorReadings<double>{}, nan_q, "q");
  for (int field = 0; field < 4; ++field) {
    BaseSensorReadings<double> base;
    Eigen::Vector3d* vectors[] = {&base.specific_force, &base.sensor_position, &base.angular_velocity, &base.angular_acceleration};
    (*vectors[field])[1] = nan;
    expectNonFinite(base, q, "a base field");
  }
  // Finite but absurd: the rate squared overflows. Flagged, never handed out as a torque.
  BaseSensorReadings<double> absurd;
  absurd.angular_velocity = Eigen::Vector3d(1e200, -1e200, 1e200);
  tau.setConstant(7.0);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, q, absurd, tau), Status::NonFiniteResult);
  EXPECT_TRUE(tau.isZero(0.0));
}

}  // namespace
