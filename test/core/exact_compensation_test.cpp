// exactCompensation(): the hold torque on a base that rotates. Closed forms for one link (the
// angular-acceleration and centripetal terms, revolute and prismatic), the reduction to G(q, -f)
// without rotation, the sensor's lever arm, and every error path.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "torque_compare.hpp"

namespace {
using gravcomp::BaseMotionState;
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

double exactOne(const DynChain& chain, double q, const BaseMotionState<double>& base) {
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
  BaseMotionState<double> base;
  base.specific_force.setZero();
  base.angular_acceleration = Eigen::Vector3d(0, 0, 1.7);
  for (double q : {0.0, 0.8, -2.1}) EXPECT_NEAR(exactOne(chain, q, base), (izz + m * r * r) * 1.7, 1e-13) << q;
}

TEST(ExactCompensation, SpinningAboutTheJointAxisNeedsNoTorque) {
  // Centripetal force points at the axis; a principal axis along z adds no gyroscopic moment.
  const DynChain chain = oneLink(gravcomp::JointType::Revolute, Eigen::Vector3d::UnitZ(), 1.5, Eigen::Vector3d(0.4, 0.1, 0.2),
                                 Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal());
  BaseMotionState<double> base;
  base.specific_force.setZero();
  base.angular_velocity = Eigen::Vector3d(0, 0, 3.0);
  EXPECT_NEAR(exactOne(chain, 0.6, base), 0.0, 1e-13);
}

TEST(ExactCompensation, APrismaticJointHoldsTheCentripetalForce) {
  // Sliding along x on a base spinning about z at w: the link needs -m w^2 (q + c_x) along x.
  const double m = 3.0, cx = 0.25, w = 2.0;
  const DynChain chain = oneLink(gravcomp::JointType::Prismatic, Eigen::Vector3d::UnitX(), m, Eigen::Vector3d(cx, 0, 0),
                                 Eigen::Matrix3d::Identity() * 0.01);
  BaseMotionState<double> base;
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
  BaseMotionState<double> base;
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
      BaseMotionState<double> base;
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
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, short_q, BaseMotionState<double>{}, tau), Status::SizeMismatch);
  EXPECT_TRUE(tau.isZero(0.0));
  Eigen::VectorXd short_tau = Eigen::VectorXd::Constant(3, 7.0);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, q, BaseMotionState<double>{}, short_tau), Status::SizeMismatch);

  const auto expectNonFinite = [&](const BaseMotionState<double>& base, const Eigen::VectorXd& at, const char* what) {
    tau.setConstant(7.0);
    EXPECT_EQ(gravcomp::exactCompensation(chain, ws, at, base, tau), Status::NonFiniteInput) << what;
    EXPECT_TRUE(tau.isZero(0.0)) << what;
  };
  Eigen::VectorXd nan_q = q;
  nan_q[2] = nan;
  expectNonFinite(BaseMotionState<double>{}, nan_q, "q");
  for (int field = 0; field < 4; ++field) {
    BaseMotionState<double> base;
    Eigen::Vector3d* vectors[] = {&base.specific_force, &base.sensor_position, &base.angular_velocity, &base.angular_acceleration};
    (*vectors[field])[1] = nan;
    expectNonFinite(base, q, "a base field");
  }
  // Finite but absurd: the rate squared overflows. Flagged, never handed out as a torque.
  BaseMotionState<double> absurd;
  absurd.angular_velocity = Eigen::Vector3d(1e200, -1e200, 1e200);
  tau.setConstant(7.0);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, q, absurd, tau), Status::NonFiniteResult);
  EXPECT_TRUE(tau.isZero(0.0));
}

}  // namespace
