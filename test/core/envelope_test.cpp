// envelope.hpp directly, against values derived by hand: checkBounds() on each kind of bad bound,
// the closed forms of maximizeOverBaseMotion() and worstMagnitude() for one limit at a time and for
// a tilt with a horizontal push, and actuatorEnvelope() of a pendulum, whose worst case over the
// base's motions and the joint's turn has a closed form. Bad options throw ArgumentError.
//
// Notation: g = 9.81 m/s^2; the base tilts by up to T, accelerates vertically in [v_min, v_max]
// (up positive) and horizontally by up to H. The apparent gravity is g_B = w u + h with u the
// world's up seen in B (within T of z), w in [-g - v_max, -g - v_min], h perpendicular to u, |h| <= H.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/envelope.hpp"
#include "gravcomp/gravcomp.hpp"

namespace {

using gravcomp::ArgumentError;
using gravcomp::BaseMotionLimits;
using gravcomp::Chain;
using gravcomp::Dynamic;
constexpr double kG = gravcomp::kStandardGravity;
constexpr double kDeg = M_PI / 180.0;

BaseMotionLimits limits(double tilt, double v_min, double v_max, double h) {
  BaseMotionLimits b;
  b.tilt_max = tilt;
  b.vertical_min = v_min;
  b.vertical_max = v_max;
  b.horizontal_max = h;
  return b;
}

TEST(EnvelopeBounds, EachBadBoundIsNamed) {
  EXPECT_EQ(gravcomp::checkBounds(limits(0.3, -2, 2, 1)), "");
  EXPECT_EQ(gravcomp::checkBounds(limits(M_PI / 2, -50, -20, 0)), "") << "free fall and beyond is allowed";
  EXPECT_EQ(gravcomp::checkBounds(limits(NAN, 0, 0, 0)), "the base motion bounds must be finite numbers");
  EXPECT_EQ(gravcomp::checkBounds(limits(0, 0, INFINITY, 0)), "the base motion bounds must be finite numbers");
  EXPECT_EQ(gravcomp::checkBounds(limits(-0.1, 0, 0, 0)), "the tilt limit must be 0 or more");
  EXPECT_EQ(gravcomp::checkBounds(limits(M_PI / 2 + 1e-6, 0, 0, 0)), "the tilt limit must be at most 90 degrees");
  EXPECT_EQ(gravcomp::checkBounds(limits(0, 0, 0, -1)), "the horizontal acceleration limit must be 0 or more");
  EXPECT_EQ(gravcomp::checkBounds(limits(0, 2, 1, 0)), "the vertical acceleration's minimum is above its maximum");
  EXPECT_EQ(gravcomp::checkBounds(limits(0, 0, 2e6, 0)), "accelerations beyond 1e6 m/s^2 are not a base motion");
  BaseMotionLimits no_gravity = limits(0, 0, 0, 0);
  no_gravity.gravity_magnitude = 0.0;
  EXPECT_EQ(gravcomp::checkBounds(no_gravity), "gravity must be positive");
}

TEST(EnvelopeClosedForm, LevelAndStillIsGravityAlone) {
  const BaseMotionLimits still = limits(0, 0, 0, 0);
  const Eigen::Vector3d a(0.3, -0.2, 0.5);
  // One apparent gravity, (0, 0, -g): a . g_B = -0.5 g.
  EXPECT_NEAR(gravcomp::maximizeOverBaseMotion(a, still).value, -0.5 * kG, 1e-14);
  EXPECT_NEAR(gravcomp::worstMagnitude(a, still), 0.5 * kG, 1e-14);
  EXPECT_EQ(gravcomp::worstMagnitude(Eigen::Vector3d::Zero(), limits(0.5, -1, 1, 2)), 0.0);
}

TEST(EnvelopeClosedForm, TiltAloneTurnsGravityByUpToTheLimit) {
  // a along x: g_B = -g u, a . g_B = -g u_x, largest with u tilted by T toward -x: g sin T.
  const double tilt = 30 * kDeg;
  const gravcomp::WorstBaseState s = gravcomp::maximizeOverBaseMotion(Eigen::Vector3d::UnitX(), limits(tilt, 0, 0, 0));
  EXPECT_NEAR(s.value, kG * 0.5, 1e-13);
  EXPECT_NEAR(s.tilt, tilt, 1e-13);
  EXPECT_LT((s.g_B - Eigen::Vector3d(kG * 0.5, 0, -kG * std::sqrt(0.75))).norm(), 1e-13);
  EXPECT_LT((s.tilt_axis_B - Eigen::Vector3d::UnitY()).norm(), 1e-13);  // u x z, u = (-sin T, 0, cos T)
  EXPECT_NEAR(s.vertical, 0.0, 1e-13);
  EXPECT_LT(s.horizontal_acceleration_B.norm(), 1e-13);
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d(0, -2, 0), limits(tilt, 0, 0, 0)), 2 * kG * 0.5, 1e-13);
}

TEST(EnvelopeClosedForm, VerticalAccelerationScalesGravity) {
  // a along z: a . g_B = w, in [-g - v_max, -g - v_min] = [-12.81, -7.81].
  const BaseMotionLimits b = limits(0, -2, 3, 0);
  const gravcomp::WorstBaseState s = gravcomp::maximizeOverBaseMotion(Eigen::Vector3d::UnitZ(), b);
  EXPECT_NEAR(s.value, -kG + 2, 1e-13);
  EXPECT_NEAR(s.vertical, -2.0, 1e-13);
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d::UnitZ(), b), kG + 3, 1e-13);
  // Beyond free fall the apparent gravity points up: w in [-g + 11, -g + 25], so |a . g_B| <= 25 - g.
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d::UnitZ(), limits(0, -25, -11, 0)), 25 - kG, 1e-13);
}

TEST(EnvelopeClosedForm, HorizontalAccelerationAddsAcrossGravity) {
  // Level: g_B = (h_x, h_y, -g), |h| <= H.
  const BaseMotionLimits b = limits(0, 0, 0, 3);
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d::UnitX(), b), 3.0, 1e-13);
  EXPECT_NEAR(gravcomp::maximizeOverBaseMotion(Eigen::Vector3d(1, 0, 1), b).value, 3.0 - kG, 1e-13);
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d(1, 0, 1), b), kG + 3.0, 1e-13);
  const gravcomp::WorstBaseState s = gravcomp::maximizeOverBaseMotion(Eigen::Vector3d(0, 1, 0), b);
  EXPECT_LT((s.horizontal_acceleration_B - Eigen::Vector3d(0, -3, 0)).norm(), 1e-13) << "the base accelerates away from where g_B leans";
}

TEST(EnvelopeClosedForm, TiltAndHorizontalPushTogether) {
  // a along x, u tilted by psi toward -x: a . g_B = g sin psi + H cos psi (h along a's part across u),
  // increasing up to psi = atan(g / H) = 73 deg, so at T = 10 deg: g sin T + H cos T.
  const double tilt = 10 * kDeg, h = 3.0;
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d::UnitX(), limits(tilt, 0, 0, h)), kG * std::sin(tilt) + h * std::cos(tilt), 1e-13);
  // Past the stationary point the maximum is |g_B| itself: sqrt(g^2 + H^2).
  EXPECT_NEAR(gravcomp::worstMagnitude(Eigen::Vector3d::UnitX(), limits(80 * kDeg, 0, 0, h)), std::hypot(kG, h), 1e-13);
}

// One revolute joint at the base origin about `axis`; a point mass m at r along the link's x.
Chain<double, Dynamic> pendulum(const Eigen::Vector3d& axis, double m, double r) {
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec joint;
  joint.name = "pivot";
  joint.link_name = "bob";
  joint.axis = axis;
  joint.link.mass = m;
  joint.link.com = Eigen::Vector3d(r, 0, 0);
  spec.joints.push_back(joint);
  return Chain<double, Dynamic>(spec);
}

// A pendulum about the vertical axis holds m r times the horizontal part of g_B, whatever q. Over
// the bounds that part is at most |w| sin T + H cos T (tilt T toward the push; while tan T <=
// |w| / H), |w| at most g + v_max. Level and still it holds nothing.
TEST(EnvelopePendulum, AboutTheVerticalTheWorstCaseIsTheTiltAndPush) {
  const double m = 2.0, r = 0.25, tilt = 20 * kDeg, h = 3.0, w = kG + 3.0;
  const BaseMotionLimits b = limits(tilt, -2, 3, h);
  gravcomp::EnvelopeOptions options;
  options.curve_points = 5;
  const gravcomp::Envelope e = gravcomp::actuatorEnvelope(pendulum(Eigen::Vector3d::UnitZ(), m, r), b, options);
  ASSERT_EQ(e.joints.size(), 1u);
  EXPECT_TRUE(e.motors.empty());
  EXPECT_TRUE(e.full_grid);
  EXPECT_EQ(e.swept, 16);
  const gravcomp::OutputWorstCase& j = e.joints[0];
  EXPECT_NEAR(j.worst, m * r * (w * std::sin(tilt) + h * std::cos(tilt)), 1e-12);
  EXPECT_NEAR(std::abs(j.signed_value), j.worst, 0.0);
  EXPECT_NEAR(j.state.tilt, tilt, 1e-12);
  EXPECT_NEAR(j.state.vertical, 3.0, 1e-12);
  EXPECT_NEAR(j.state.horizontal_acceleration_B.norm(), h, 1e-12);
  EXPECT_NEAR(j.level, 0.0, 1e-15);
  ASSERT_EQ(e.curve_tilts.size(), 5u);
  ASSERT_EQ(j.curve.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double t = tilt * static_cast<double>(k) / 4;
    EXPECT_NEAR(e.curve_tilts[k], t, 1e-15);
    EXPECT_NEAR(j.curve[k], m * r * (w * std::sin(t) + h * std::cos(t)), 1e-12) << k;
  }
  EXPECT_EQ(j.payload_mass, 0.0);
}

// About a horizontal axis the bob turns through every direction of the plane across the axis, so
// the worst case is m r |g_B| at its largest, sqrt((g + v_max)^2 + H^2); level and still, m r g.
TEST(EnvelopePendulum, AboutAHorizontalAxisTheWorstCaseIsTheLargestApparentGravity) {
  const double m = 1.5, r = 0.4;
  const gravcomp::Envelope e = gravcomp::actuatorEnvelope(pendulum(Eigen::Vector3d::UnitY(), m, r), limits(15 * kDeg, -4, 2, 2.5));
  const gravcomp::OutputWorstCase& j = e.joints[0];
  EXPECT_NEAR(j.worst, m * r * std::hypot(kG + 2, 2.5), 1e-9);
  EXPECT_NEAR(j.level, m * r * kG, 1e-9);
  EXPECT_GE(j.q[0], -M_PI);
  EXPECT_LE(j.q[0], M_PI);
}

TEST(EnvelopePendulum, APayloadAndAMotorMapScaleTheWorstCase) {
  // A payload of up to 1.5 kg at 0.4 m on the bob's link adds 1.5 * 0.4 to m r; a motor behind a
  // 1:-3 transmission (motor torque = -3 joint torque) sees three times the joint's worst case.
  const double m = 2.0, r = 0.25, tilt = 20 * kDeg, h = 3.0, w = kG + 3.0;
  gravcomp::EnvelopeOptions options;
  options.payload_link = 0;
  options.payload_mass_max = 1.5;
  options.payload_com = Eigen::Vector3d(0.4, 0, 0);
  options.motor_map = Eigen::MatrixXd::Constant(1, 1, -3.0);
  const gravcomp::Envelope e = gravcomp::actuatorEnvelope(pendulum(Eigen::Vector3d::UnitZ(), m, r), limits(tilt, -2, 3, h), options);
  const double closed_form = (m * r + 1.5 * 0.4) * (w * std::sin(tilt) + h * std::cos(tilt));
  ASSERT_EQ(e.motors.size(), 1u);
  EXPECT_NEAR(e.joints[0].worst, closed_form, 1e-12);
  EXPECT_EQ(e.joints[0].payload_mass, 1.5);
  EXPECT_NEAR(e.motors[0].worst, 3 * closed_form, 3e-12);
}

TEST(EnvelopeErrors, BadOptionsThrowArgumentError) {
  const Chain<double, Dynamic> chain = pendulum(Eigen::Vector3d::UnitZ(), 1.0, 0.2);
  const BaseMotionLimits ok = limits(0.1, 0, 0, 0);
  const auto fails = [&](const BaseMotionLimits& b, const gravcomp::EnvelopeOptions& o, const std::string& message) {
    try {
      (void)gravcomp::actuatorEnvelope(chain, b, o);
      ADD_FAILURE() << "no error for: " << message;
    } catch (const ArgumentError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  fails(limits(-1, 0, 0, 0), {}, "the tilt limit must be 0 or more");
  gravcomp::EnvelopeOptions o;
  o.grid = 1;
  fails(ok, o, "the grid needs 2 to 10000 points per joint");
  o = {};
  o.curve_points = 1;
  fails(ok, o, "the sweep, refinement and curve sizes must be positive");
  o = {};
  o.payload_link = 1;
  fails(ok, o, "the payload needs a link of the chain and a finite mass of 0 or more");
  o = {};
  o.motor_map = Eigen::MatrixXd::Identity(2, 2);
  fails(ok, o, "the motor map must be a finite 1 x 1 matrix");
  o = {};
  o.payload_link = 0;
  o.payload_mass_max = 1.0;
  o.payload_com = Eigen::Vector3d(NAN, 0, 0);
  fails(ok, o, "the payload's position must be finite");
  // A payload already there would be replaced, so it is refused.
  Chain<double, Dynamic> loaded = chain;
  ASSERT_EQ(loaded.setPayload(0, 0.5, Eigen::Vector3d::Zero()), gravcomp::Status::Ok);
  o.payload_com.setZero();
  EXPECT_THROW((void)gravcomp::actuatorEnvelope(loaded, ok, o), ArgumentError);
  // A prismatic joint without limits has no range to search.
  gravcomp::ChainSpec slide;
  slide.joints.resize(1);
  slide.joints[0].name = "slide";
  slide.joints[0].type = gravcomp::JointType::Prismatic;
  slide.joints[0].link.mass = 1.0;
  try {
    (void)gravcomp::actuatorEnvelope(Chain<double, Dynamic>(slide), ok);
    ADD_FAILURE() << "no error for the prismatic joint";
  } catch (const gravcomp::Error& e) {  // ArgumentError is a gravcomp::Error
    EXPECT_EQ(std::string(e.what()), "joint 'slide' is prismatic without limits: no range to search");
    EXPECT_NE(dynamic_cast<const ArgumentError*>(&e), nullptr);
  }
}

}  // namespace
