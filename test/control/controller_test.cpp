// The control law against the library's compensation and against its own rules, state by state.
#include <cmath>
#include <limits>
#include <atomic>
#include <random>
#include <thread>
#include <type_traits>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "gravcomp/control.hpp"
#include "gravcomp/gravcomp.hpp"

namespace {
using namespace gravcomp::control;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

const DynChain& raven() {
  static const DynChain chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  return chain;
}

ControllerConfig config(Mode mode) {
  ControllerConfig c;
  c.mode = mode;
  ravenJointGains(c.kp, c.kd);
  c.target.home = gravcomp::raven::home();
  c.max_torque = Eigen::Vector3d::Constant(1e6);  // these tests look at the terms; the limits have their own
  c.clock.step_slack = 1000.0;                    // and these step through time; the clock has its own
  c.clock.max_trajectory_step = 1000.0;
  return c;
}

// PD+DG on a joint sine, with the default clock rules (the other tests widen them).
ControllerConfig movingTargetWithTheRealClock() {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.clock = RunClockSettings{};
  cfg.target.kind = TargetConfig::Kind::JointSine;
  cfg.target.sine_amplitude = Eigen::Vector3d(0.1, 0.1, 0.01);
  return cfg;
}

// A joint state of run 0 at rest (or moving at qdot), arriving at its own stamp on the
// controller's clock unless `arrival` says otherwise.
struct State {
  std::int64_t utime;
  Eigen::VectorXd q, qdot;
  std::int64_t run_id = 0;
  std::int64_t arrival;
  State(std::int64_t t, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(), std::int64_t run = 0)
      : utime(t), q(position), qdot(velocity), run_id(run), arrival(t) {}
  State& at(std::int64_t arrival_us) {
    arrival = arrival_us;
    return *this;
  }
  JointState view() const { return JointState{utime, run_id, q, qdot}; }
};
TickVerdict tick(Controller& c, const State& s) { return c.tick(s.view(), s.arrival); }
bool answered(Controller& c, const State& s) { return tick(c, s) == TickVerdict::Commanded; }
void accel(Controller& c, std::int64_t utime, const Eigen::Vector3d& f) { (void)c.offerAccelerometer(utime, f); }
void gyro(Controller& c, std::int64_t utime, const Eigen::Vector3d& w) { (void)c.offerGyro(utime, w); }
bool has(const Controller& c, std::uint32_t bit) { return (c.output().flags & bit) != 0; }

// Both keep a reference to their chain: a temporary one (loadUrdf(path) passed straight in)
// would dangle, so it must not compile, while a named chain must.
static_assert(std::is_constructible_v<Controller, const DynChain&, const ControllerConfig&>);
static_assert(!std::is_constructible_v<Controller, DynChain&&, const ControllerConfig&>);
static_assert(!std::is_constructible_v<Controller, const DynChain&&, const ControllerConfig&>);
static_assert(std::is_constructible_v<TargetGenerator, const DynChain&, const TargetConfig&>);
static_assert(!std::is_constructible_v<TargetGenerator, DynChain&&, const TargetConfig&>);
static_assert(!std::is_constructible_v<TargetGenerator, const DynChain&&, const TargetConfig&>);

const Eigen::Vector3d kTilted(0.0, 9.81 * std::sin(0.35), 9.81 * std::cos(0.35));  // base tilted 0.35 rad about x
const Eigen::Vector3d kQ(0.4, 1.4, 0.35);

TEST(Controller, WithoutASensorUsesLevelGravityAndSaysSo) {
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(0, kQ)));
  EXPECT_TRUE(c.output().gravity.isApprox(gravcomp::levelGravity()));
  EXPECT_TRUE(has(c, flag::kNoSensor));
  EXPECT_EQ(c.output().sensor_age, -1.0);
  EXPECT_TRUE(c.output().dg.isApprox(c.output().sg, 1e-14));
}

TEST(Controller, EveryModeComputesEveryTermAndAppliesItsOwn) {
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  Eigen::VectorXd dg(3), sg(3);
  ASSERT_EQ(gravcomp::compensation(raven(), ws, Eigen::VectorXd(kQ), Eigen::Vector3d(-kTilted), dg), gravcomp::Status::Ok);
  ASSERT_EQ(gravcomp::compensation(raven(), ws, Eigen::VectorXd(kQ), gravcomp::levelGravity(), sg), gravcomp::Status::Ok);
  Eigen::MatrixXd kp, kd;
  ravenJointGains(kp, kd);
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::SG, Mode::PD_EXACT}) {
    SCOPED_TRACE(modeName(mode));
    Controller c(raven(), config(mode));
    accel(c, 0, kTilted);
    ASSERT_TRUE(answered(c, State(1000, kQ, Eigen::Vector3d(0.1, -0.2, 0.01))));
    const Output& out = c.output();
    EXPECT_TRUE(out.dg.isApprox(dg, 1e-12));
    EXPECT_TRUE(out.sg.isApprox(sg, 1e-12));
    EXPECT_TRUE(out.exact.isApprox(dg, 1e-12));  // no gyro: no rotation
    // PD: Kp (home - q) + Kd (0 - qdot), a held target having no velocity.
    const Eigen::Vector3d pd = kp * (gravcomp::raven::home() - kQ) - kd * Eigen::Vector3d(0.1, -0.2, 0.01);
    EXPECT_TRUE(out.pd.isApprox(pd, 1e-12));
    const Eigen::Vector3d expected = mode == Mode::PD ? pd : mode == Mode::PD_SG ? Eigen::Vector3d(pd + sg)
                                   : mode == Mode::DG ? Eigen::Vector3d(dg) : mode == Mode::SG ? Eigen::Vector3d(sg) : Eigen::Vector3d(pd + dg);
    EXPECT_TRUE(out.torque.isApprox(expected, 1e-12));
    EXPECT_EQ(out.state_utime, 1000);
  }
}

TEST(Controller, ModesAreNamedAndParsed) {
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::SG, Mode::PD_EXACT}) {
    Mode parsed = Mode::PD_DG;
    EXPECT_TRUE(parseMode(modeName(mode), parsed));
    EXPECT_EQ(parsed, mode);
  }
  Mode untouched = Mode::SG;
  EXPECT_FALSE(parseMode("pd+", untouched));
  EXPECT_FALSE(parseMode("", untouched));
  EXPECT_EQ(untouched, Mode::SG);
}

// The RAVEN software damps the velocity error (mpos_PD_control: mvel_d - mvel); absolute damping
// is there for those who want the textbook law.
TEST(Controller, DampingActsOnTheVelocityErrorUnlessAbsoluteIsAsked) {
  ControllerConfig cfg = config(Mode::PD);
  cfg.target.kind = TargetConfig::Kind::JointSine;
  cfg.target.sine_amplitude = Eigen::Vector3d(0.1, 0.05, 0.01);
  cfg.target.period = 2.0;
  Eigen::MatrixXd kp, kd;
  ravenJointGains(kp, kd);
  for (Damping damping : {Damping::VelocityError, Damping::AbsoluteVelocity}) {
    cfg.damping = damping;
    Controller c(raven(), cfg);
    ASSERT_TRUE(answered(c, State(0, gravcomp::raven::home())));
    const Eigen::Vector3d qdot(0.2, 0.1, 0.0);
    ASSERT_TRUE(answered(c, State(100000, gravcomp::raven::home(), qdot)));
    const double w = 2 * M_PI / 2.0;
    const Eigen::Vector3d qd_dot = Eigen::Vector3d(0.1, 0.05, 0.01) * w * std::cos(w * 0.1);
    EXPECT_TRUE(c.output().target_velocity.isApprox(qd_dot, 1e-12));
    const Eigen::Vector3d e = c.output().target - gravcomp::raven::home();
    const Eigen::Vector3d expected = damping == Damping::VelocityError ? Eigen::Vector3d(kp * e + kd * (qd_dot - qdot))
                                                                       : Eigen::Vector3d(kp * e - kd * qdot);
    EXPECT_TRUE(c.output().pd.isApprox(expected, 1e-12));
  }
}

// A joint target's velocity is the derivative of its position at the same instant t: the
// generator is asked for both at once, and the controller asks at the state's trajectory time
// (DampingActsOnTheVelocityErrorUnlessAbsoluteIsAsked). So it must match the closed form at t,
// and a central difference of the positions around t (step h: truncation A w^3 h^2 / 6, about
// 1e-11 rad/s, and rounding eps |q| / h, about 3e-11 rad/s). A velocity one 1 ms tick late is
// off by A w^2 x 1 ms, about 2e-4 rad/s on the sine, and by a whole segment's slope just after a
// waypoint.
TEST(Controller, JointTargetVelocitiesAreTheExactDerivativesAtTheSameInstant) {
  const double h = 1e-5, tolerance = 1e-9;
  const Eigen::Vector3d amplitude(0.1, 0.05, 0.01);
  const double period = 4.0, w = 2.0 * M_PI / period;
  TargetConfig sine;
  sine.home = gravcomp::raven::home();
  sine.kind = TargetConfig::Kind::JointSine;
  sine.sine_amplitude = amplitude;
  sine.period = period;
  TargetConfig waypoints = sine;
  waypoints.kind = TargetConfig::Kind::JointWaypoints;
  const Eigen::Vector3d p0(0.5, 1.5, 0.4), p1(0.6, 1.4, 0.42), p2(0.5, 1.5, 0.4);
  waypoints.waypoints = {(Eigen::Vector4d() << 0, p0).finished(), (Eigen::Vector4d() << 2, p1).finished(),
                         (Eigen::Vector4d() << 3, p2).finished()};
  // Piecewise linear: the slope of the segment t lies in, zero before the first and after the last.
  const auto waypointSlope = [&](double t) -> Eigen::Vector3d {
    if (t <= 0.0 || t > 3.0) return Eigen::Vector3d::Zero();
    return t <= 2.0 ? Eigen::Vector3d((p1 - p0) / 2.0) : Eigen::Vector3d(p2 - p1);
  };
  TargetGenerator sine_target(raven(), sine), waypoint_target(raven(), waypoints);
  Eigen::VectorXd q0(3), q1(3), q(3), v(3), ignored(3);
  for (double time : {0.3, 1.1, 2.0005, 2.5, 3.0005, 9.3, 17.7}) {
    SCOPED_TRACE(time);
    sine_target.at(time, q, v);
    const Eigen::Vector3d exact = amplitude * w * std::cos(w * time);
    EXPECT_LT((v - exact).cwiseAbs().maxCoeff(), 1e-12) << v.transpose() << " vs " << exact.transpose();
    sine_target.at(time - h, q0, ignored);
    sine_target.at(time + h, q1, ignored);
    EXPECT_LT((v - (q1 - q0) / (2 * h)).cwiseAbs().maxCoeff(), tolerance);

    waypoint_target.at(time, q, v);
    EXPECT_LT((v - waypointSlope(time)).cwiseAbs().maxCoeff(), 1e-12) << v.transpose();
    waypoint_target.at(time - h, q0, ignored);
    waypoint_target.at(time + h, q1, ignored);
    EXPECT_LT((v - (q1 - q0) / (2 * h)).cwiseAbs().maxCoeff(), tolerance);
  }
}

// The Cartesian target's joint velocity is J+ xdot at the IK's joint positions, with the damped
// pseudo-inverse J+ = J^T (J J^T + lambda^2 I)^-1, lambda^2 = 1e-6. So the tool moves at the
// path's velocity xdot except for lambda^2 (J J^T + lambda^2 I)^-1 xdot: a relative error of at
// most lambda^2 / (sigma_min^2 + lambda^2), sigma_min J's smallest singular value (about 3e-4
// on this path, where sigma_min is about 0.06 m; not a lag: it is there at every instant). The
// IK's joint positions themselves move the tool along the path, to the IK's 1e-9 m.
TEST(Controller, CartesianTargetVelocityMovesTheToolAlongThePath) {
  TargetConfig t;
  t.home = gravcomp::raven::home();
  t.kind = TargetConfig::Kind::Cartesian;
  TargetGenerator g(raven(), t);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  gravcomp::Chain<double, gravcomp::Dynamic>::Jacobian jacobian(6, 3);
  const double lambda_squared = 1e-6, h = 1e-4;
  Eigen::VectorXd q0(3), q1(3), q(3), v(3), ignored(3);
  for (double time : {0.3, 1.1, 2.5, 9.3, 17.7}) {
    SCOPED_TRACE(time);
    // The IK needs a few ticks to converge: run up to the point first.
    for (double s = time - 0.05; s < time - h; s += 0.001) g.at(s, ignored, ignored);
    g.at(time - h, q0, ignored);
    const Eigen::Vector3d tool0 = g.toolTarget();
    g.at(time, q, v);
    g.at(time + h, q1, ignored);
    const Eigen::Vector3d path_velocity = (g.toolTarget() - tool0) / (2 * h);  // truncation ~1e-9 m/s
    ASSERT_GT(path_velocity.norm(), 1e-3);
    ASSERT_EQ(gravcomp::forwardKinematics(raven(), ws, q), gravcomp::Status::Ok);
    ASSERT_EQ(gravcomp::toolJacobian(raven(), ws, jacobian), gravcomp::Status::Ok);
    const Eigen::Matrix3d jjt = jacobian.topRows<3>() * jacobian.topRows<3>().transpose();
    const double sigma_min_squared = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(jjt).eigenvalues()[0];
    const double damping_bound = lambda_squared / (sigma_min_squared + lambda_squared);
    const double tool_error = (jacobian.topRows<3>() * v - path_velocity).norm() / path_velocity.norm();
    EXPECT_LT(tool_error, damping_bound + 1e-7) << "damping bound " << damping_bound;
    // The IK stops within 1e-9 m of the path, at both ends of the difference.
    const double ik_error = (jacobian.topRows<3>() * (q1 - q0) / (2 * h) - path_velocity).norm();
    EXPECT_LT(ik_error, 2 * 1e-9 / (2 * h) + 1e-7) << "m/s";
    // In joint space, the two through J^-1 (|J^-1| up to 1 / sigma_min).
    const Eigen::VectorXd difference = (q1 - q0) / (2 * h);
    EXPECT_LT((v - difference).norm(), 2e-3 * std::max(1.0, difference.norm())) << v.transpose() << " vs " << difference.transpose();
  }
}

TEST(Controller, HoldsTargetApproachesEachPoseFromBothSidesAndHolds) {
  TargetConfig t;
  t.home = gravcomp::raven::home();
  t.kind = TargetConfig::Kind::HoldSequence;
  const Eigen::Vector3d home = gravcomp::raven::home();
  t.hold_poses = {home, home + Eigen::Vector3d(0.3, -0.2, 0.05), home + Eigen::Vector3d(-0.4, 0.3, -0.1)};
  t.move_time = 1.0;
  t.hold_time = 2.0;
  TargetGenerator g(raven(), t);
  Eigen::VectorXd q(3), v(3), q0(3), q1(3), ignored(3);
  for (int visit = 0; visit < 8; ++visit) {
    SCOPED_TRACE(visit);
    const Eigen::VectorXd& pose = t.hold_poses[static_cast<std::size_t>((visit / 2) % 3)];
    const double start = 3.0 * visit;
    // Half way: at the approach point, below the pose on even visits and above it on odd ones.
    g.at(start + 0.5, q, v);
    const Eigen::VectorXd side = q - pose;
    const Eigen::Vector3d expected = (visit % 2 ? 1.0 : -1.0) * Eigen::Vector3d(0.05, 0.05, 0.01);
    for (int i = 0; i < 3; ++i) {
      if (pose[i] + expected[i] > raven().lowerLimits()[i] && pose[i] + expected[i] < raven().upperLimits()[i]) {
        EXPECT_NEAR(side[i], expected[i], 1e-12) << i;
      }
    }
    for (double s = start + 1.0; s < start + 3.0; s += 0.25) {
      g.at(s, q, v);
      EXPECT_TRUE(q.isApprox(pose)) << s;
      EXPECT_EQ(v.norm(), 0.0);
    }
    // Smooth: the velocity is the derivative, and it is zero where the legs meet.
    for (double s : {start + 0.2, start + 0.7}) {
      g.at(s - 1e-5, q0, ignored);
      g.at(s, q, v);
      g.at(s + 1e-5, q1, ignored);
      EXPECT_LT((v - (q1 - q0) / 2e-5).norm(), 1e-5);
    }
    g.at(start + 0.5, q, v);
    EXPECT_LT(v.norm(), 1e-12);
    // The last leg stops without a jolt: its deceleration fades to nothing at the pose (so that a
    // heavy joint stops on its friction, still moving the way it came, and does not overshoot).
    // Half way along it the deceleration is 5 span / (0.5 s)^2; in its last 0.5 % it is 3e-4 of that.
    const auto acceleration = [&](double s) {
      g.at(s - 1e-4, q0, ignored);
      g.at(s + 1e-4, q1, ignored);
      g.at(s, q, v);
      return Eigen::VectorXd((q1 - 2 * q + q0) / 1e-8);
    };
    const Eigen::VectorXd span = pose - (pose + expected).cwiseMax(raven().lowerLimits()).cwiseMin(raven().upperLimits());
    const Eigen::VectorXd middle = acceleration(start + 0.75);
    EXPECT_LT((middle + 20.0 * span).norm(), 1e-4 * span.norm() + 1e-9);
    EXPECT_LT(acceleration(start + 0.9975).norm(), 1e-3 * middle.norm() + 1e-9);
    // The hold is named while the target is still, never while it moves: pair = visit / 2
    // (counting on through the rounds), side -1 from below, +1 from above.
    for (double s = start; s < start + 3.0; s += 0.125) {
      const gravcomp::control::HoldPhase phase = g.holdPhase(s);
      g.at(s, q, v);
      const bool still = s >= start + 1.0;
      EXPECT_EQ(phase.pair, still ? visit / 2 : -1) << s;
      EXPECT_EQ(phase.side, still ? (visit % 2 ? 1 : -1) : 0) << s;
      if (still) {
        EXPECT_EQ(v.norm(), 0.0);
      }
    }
  }
  EXPECT_EQ(g.holdPhase(-1.0).pair, -1);
  for (double s = 0; s < 30; s += 0.01) {
    g.at(s, q, v);
    EXPECT_TRUE((q.array() >= raven().lowerLimits().array()).all() && (q.array() <= raven().upperLimits().array()).all()) << s;
  }
  TargetConfig bad = t;
  bad.hold_poses = {Eigen::Vector3d(10, 0, 0)};
  EXPECT_THROW(TargetGenerator(raven(), bad), gravcomp::control::ConfigError);
  bad.hold_poses.clear();
  EXPECT_THROW(TargetGenerator(raven(), bad), gravcomp::control::ConfigError);
}

TEST(Controller, StaleReadingHoldsThenRampsToLevel) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.accel.stale_after = 0.1;
  cfg.accel.ramp_time = 1.0;
  Controller c(raven(), cfg);
  accel(c, 0, kTilted);
  ASSERT_TRUE(answered(c, State(50000, kQ)));  // 50 ms old: fresh
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
  EXPECT_FALSE(has(c, flag::kSensorStale | flag::kGravityRamp));
  EXPECT_NEAR(c.output().sensor_age, 0.05, 1e-12);
  ASSERT_TRUE(answered(c, State(600000, kQ)));  // 0.6 s: half way down the ramp
  EXPECT_TRUE(has(c, flag::kSensorStale));
  EXPECT_TRUE(has(c, flag::kGravityRamp));
  EXPECT_TRUE(c.output().gravity.isApprox(0.5 * (-kTilted) + 0.5 * gravcomp::levelGravity(), 1e-12));
  ASSERT_TRUE(answered(c, State(2000000, kQ)));  // past the ramp: level
  EXPECT_TRUE(c.output().gravity.isApprox(gravcomp::levelGravity(), 1e-14));
  EXPECT_TRUE(has(c, flag::kSensorStale));
  EXPECT_FALSE(has(c, flag::kGravityRamp));
  accel(c, 2000000, kTilted);  // a fresh reading brings it back
  ASSERT_TRUE(answered(c, State(2001000, kQ)));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
  EXPECT_FALSE(has(c, flag::kSensorStale));
}

TEST(Controller, BadReadingsAreRejectedCountedAndNeverApplied) {
  Controller c(raven(), config(Mode::PD_DG));
  EXPECT_EQ(c.offerAccelerometer(0, kTilted), ReadingVerdict::Accepted);
  EXPECT_EQ(c.offerAccelerometer(1000, Eigen::Vector3d(std::nan(""), 0, 9.81)), ReadingVerdict::NonFiniteInput);
  EXPECT_EQ(c.offerAccelerometer(2000, Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())), ReadingVerdict::NonFiniteInput);
  EXPECT_EQ(c.offerAccelerometer(3000, Eigen::Vector3d(0, 25.0, 9.81)), ReadingVerdict::OutOfRange);  // beyond the +-2 g range
  EXPECT_EQ(c.offerAccelerometer(3500, Eigen::Vector3d(0, 1e300, 9.81)), ReadingVerdict::OutOfRange);
  EXPECT_EQ(c.offerGyro(3500, Eigen::Vector3d(1e300, 0, 0)), ReadingVerdict::OutOfRange);
  ASSERT_TRUE(answered(c, State(4000, kQ)));
  EXPECT_EQ(c.output().counters.non_finite_input, 2);
  EXPECT_EQ(c.output().counters.out_of_range, 3);
  EXPECT_TRUE(has(c, flag::kNonFiniteInput));
  EXPECT_TRUE(has(c, flag::kOutOfRange));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));  // the last good reading
  EXPECT_NEAR(c.output().sensor_age, 0.004, 1e-12);
  ASSERT_TRUE(answered(c, State(5000, kQ)));
  EXPECT_FALSE(has(c, flag::kNonFiniteInput | flag::kOutOfRange));  // flags are per tick
  EXPECT_EQ(c.output().counters.non_finite_input, 2);                   // counters are not
  EXPECT_TRUE(c.output().torque.allFinite());
}

// The table's third row: a burst of NaN readings between two ticks counts every one, and so do
// undecodable messages; counted on the receiving thread, before any hand-off.
TEST(Controller, EveryRejectedReadingOfABurstIsCountedFromTheReceivingThread) {
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  std::thread receiver([&] {
    for (int k = 0; k < 30; ++k) accel(c, 1000 + k, Eigen::Vector3d(std::nan(""), 0, 9.8));
    for (int k = 0; k < 4; ++k) gyro(c, 1000 + k, Eigen::Vector3d(0, std::nan(""), 0));
    for (int k = 0; k < 5; ++k) c.countUndecodable();
  });
  receiver.join();
  ASSERT_TRUE(answered(c, State(2000, kQ)));
  EXPECT_EQ(c.output().counters.non_finite_input, 34);
  EXPECT_EQ(c.output().counters.size_mismatch, 5);
  EXPECT_TRUE(has(c, flag::kNonFiniteInput | flag::kSizeMismatch));
}

TEST(Controller, ReadingsArriveFromAnotherThreadWhileTheControlThreadTicks) {
  // One thread offers a steady tilted reading and a gyro rate, the other ticks: every tick sees
  // a whole reading (the tilted gravity or, before the first, level), never a torn or mixed one.
  Controller c(raven(), config(Mode::PD_DG));
  std::atomic<bool> done{false};
  std::atomic<std::int64_t> now{0};
  std::thread receiver([&] {
    while (!done) {
      accel(c, now.load(), kTilted);
      gyro(c, now.load(), Eigen::Vector3d(0.1, 0.2, 0.3));
    }
  });
  int tilted = 0;
  for (std::int64_t k = 1; tilted < 2000 && k < 100000000; ++k) {
    now = k * 10;
    ASSERT_TRUE(answered(c, State(k * 10, kQ)));
    const bool level = c.output().gravity.isApprox(gravcomp::levelGravity(), 1e-14);
    const bool tilt = c.output().gravity.isApprox(-kTilted, 1e-14);
    ASSERT_TRUE(level || tilt) << c.output().gravity.transpose();
    tilted += tilt;
  }
  done = true;
  receiver.join();
  EXPECT_EQ(tilted, 2000);
  EXPECT_EQ(c.output().counters.bad_time, 0);
}

TEST(Controller, WrongJointCountOrNonFiniteStateIsRejected) {
  Controller c(raven(), config(Mode::PD_DG));
  const Eigen::Vector2d two(0.1, 0.2);
  EXPECT_EQ(c.tick(JointState{0, 0, two, two}, 0), TickVerdict::SizeMismatch);
  EXPECT_EQ(c.output().counters.size_mismatch, 1);
  EXPECT_TRUE(has(c, flag::kSizeMismatch));
  EXPECT_EQ(c.lastRejectedJointCount(), 2);
  EXPECT_EQ(tick(c, State(0, kQ, Eigen::Vector3d(0, std::nan(""), 0))), TickVerdict::NonFiniteInput);
  EXPECT_EQ(c.output().counters.size_mismatch, 1);
  EXPECT_EQ(c.output().counters.non_finite_input, 1);
  EXPECT_TRUE(has(c, flag::kNonFiniteInput));
  c.countUndecodable();
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  EXPECT_EQ(c.output().counters.size_mismatch, 2);
  EXPECT_TRUE(has(c, flag::kSizeMismatch));
}

TEST(Controller, ReadingsStampedAheadOfTheStatesAreRejected) {
  // A reading from the future could never go stale: it is refused, counted and flagged.
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(1000000, kQ)));
  EXPECT_EQ(c.offerAccelerometer(100000000000LL, kTilted), ReadingVerdict::BadTime);
  EXPECT_EQ(c.offerGyro(100000000000LL, Eigen::Vector3d(0.1, 0, 0)), ReadingVerdict::BadTime);
  ASSERT_TRUE(answered(c, State(1001000, kQ)));
  EXPECT_EQ(c.output().counters.bad_time, 2);
  EXPECT_TRUE(has(c, flag::kBadTime));
  EXPECT_TRUE(has(c, flag::kNoSensor));
  EXPECT_TRUE(c.output().gravity.isApprox(gravcomp::levelGravity()));
}

TEST(Controller, AReadingFromTheFutureBeforeAnyStateIsNotUsedNorHeldForEver) {
  // Before the first state nothing says what time it is; a reading stamped 2^62 is accepted, but
  // the first state shows it cannot be right: it is not used, and the next good reading replaces it.
  Controller c(raven(), config(Mode::PD_DG));
  EXPECT_EQ(c.offerAccelerometer(std::int64_t{1} << 62, kTilted), ReadingVerdict::Accepted);
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  EXPECT_TRUE(has(c, flag::kNoSensor));
  EXPECT_TRUE(c.output().gravity.isApprox(gravcomp::levelGravity()));
  EXPECT_EQ(c.offerAccelerometer(1500, Eigen::Vector3d(0, 0, 9.81)), ReadingVerdict::Accepted);
  ASSERT_TRUE(answered(c, State(2000, kQ)));
  EXPECT_FALSE(has(c, flag::kNoSensor));
}

TEST(Controller, AReadingFarAheadOfTheStatesCannotShutOutTheRealOnes) {
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  EXPECT_EQ(c.offerAccelerometer(1000 + 98000, Eigen::Vector3d(3, 0, 9)), ReadingVerdict::BadTime) << "more than max_lead ahead";
  EXPECT_EQ(c.offerAccelerometer(1500, kTilted), ReadingVerdict::Accepted);
  ASSERT_TRUE(answered(c, State(2000, kQ)));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
}

TEST(Controller, AReadingOlderThanTheLastAcceptedIsRejected) {
  Controller c(raven(), config(Mode::PD_DG));
  EXPECT_EQ(c.offerAccelerometer(5000, kTilted), ReadingVerdict::Accepted);
  EXPECT_EQ(c.offerAccelerometer(4000, Eigen::Vector3d(0, 0, 9.81)), ReadingVerdict::BadTime) << "late or replayed";
  EXPECT_EQ(c.offerGyro(5000, Eigen::Vector3d(0.1, 0, 0)), ReadingVerdict::Accepted);
  EXPECT_EQ(c.offerGyro(100, Eigen::Vector3d(5, 0, 0)), ReadingVerdict::BadTime);
  ASSERT_TRUE(answered(c, State(6000, kQ)));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
  EXPECT_EQ(c.output().counters.bad_time, 2);
}

TEST(Controller, APlantRestartForgetsTheOldReadings) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.clock.confirm_states = 3;
  Controller c(raven(), cfg);
  accel(c, 5000000, kTilted);
  ASSERT_TRUE(answered(c, State(5000000, kQ)));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
  // A new run id 0.3 s after the old run fell silent: the plant started again. Its states are
  // followed once they span the takeover silence (0.25 s).
  for (int k = 0; k < 250; ++k)
    ASSERT_EQ(tick(c, State(1000 * k, kQ, Eigen::Vector3d::Zero(), 7).at(5300000 + 1000 * k)), TickVerdict::Unconfirmed) << k;
  ASSERT_TRUE(answered(c, State(250000, kQ, Eigen::Vector3d::Zero(), 7).at(5550000)));
  EXPECT_EQ(c.output().run_id, 7) << "commands carry the run id of the state they answer";
  EXPECT_TRUE(has(c, flag::kNoSensor));
  EXPECT_EQ(c.output().counters.bad_time, 0) << "a confirmed restart rejects nothing";
  accel(c, 250500, Eigen::Vector3d(0, 0, 9.81));
  ASSERT_TRUE(answered(c, State(251000, kQ, Eigen::Vector3d::Zero(), 7).at(5551000)));
  EXPECT_FALSE(has(c, flag::kNoSensor));
  EXPECT_TRUE(c.output().gravity.isApprox(gravcomp::levelGravity(), 1e-14));
}

TEST(Controller, LowPassFilterFollowsAFirstOrderLag) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.accel.lowpass_hz = 5.0;
  Controller c(raven(), cfg);
  const double tau = 1.0 / (2 * M_PI * 5.0), dt = 0.01;
  Eigen::Vector3d expected = Eigen::Vector3d(0, 0, 9.81);
  accel(c, 0, expected);
  for (int k = 1; k <= 20; ++k) {
    accel(c, k * 10000, kTilted);
    expected += dt / (tau + dt) * (kTilted - expected);
    ASSERT_TRUE(answered(c, State(k * 10000, kQ)));
    EXPECT_TRUE(c.output().gravity.isApprox(-expected, 1e-12)) << k;
  }
  EXPECT_GT((c.output().gravity + kTilted).norm(), 1e-4);                   // still lagging after 0.2 s (about 6 tau)...
  EXPECT_LT((c.output().gravity + kTilted).norm(), 0.05 * kTilted.norm());  // ...but nearly there
}

TEST(Controller, ExactModeUsesTheGyroRateAndItsDerivative) {
  ControllerConfig cfg = config(Mode::PD_EXACT);
  cfg.accel.position = Eigen::Vector3d(0.1, 0.0, -0.05);
  Controller c(raven(), cfg);
  accel(c, 0, kTilted);
  gyro(c, 0, Eigen::Vector3d(0.5, 0, 0));
  gyro(c, 10000, Eigen::Vector3d(0.6, 0, 0));
  ASSERT_TRUE(answered(c, State(10000, kQ)));
  EXPECT_FALSE(has(c, flag::kNoGyro));
  gravcomp::BaseSensorReadings<double> base;
  base.specific_force = kTilted;
  base.sensor_position = cfg.accel.position;
  base.angular_velocity = Eigen::Vector3d(0.6, 0, 0);
  base.angular_acceleration = Eigen::Vector3d(10.0, 0, 0);  // (0.6 - 0.5) / 0.01 s
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  Eigen::VectorXd exact(3);
  EXPECT_EQ(gravcomp::exactCompensation(raven(), ws, Eigen::VectorXd(kQ), base, exact), gravcomp::Status::Ok);
  EXPECT_TRUE(c.output().exact.isApprox(exact, 1e-12));
  EXPECT_TRUE(c.output().torque.isApprox(c.output().pd + exact, 1e-12));
}

TEST(Controller, TheGyroDerivativeIsBounded) {
  // Two readings 1 ms apart, 30 rad/s apart, would mean 30 000 rad/s^2: clipped to the bound.
  ControllerConfig cfg = config(Mode::PD_EXACT);
  Controller c(raven(), cfg);
  accel(c, 0, kTilted);
  gyro(c, 0, Eigen::Vector3d(-15, 0, 0));
  gyro(c, 1000, Eigen::Vector3d(15, 0, 0));
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  gravcomp::BaseSensorReadings<double> base;
  base.specific_force = kTilted;
  base.angular_velocity = Eigen::Vector3d(15, 0, 0);
  base.angular_acceleration = Eigen::Vector3d(cfg.gyro.max_angular_acceleration, 0, 0);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  Eigen::VectorXd exact(3);
  ASSERT_EQ(gravcomp::exactCompensation(raven(), ws, Eigen::VectorXd(kQ), base, exact), gravcomp::Status::Ok);
  EXPECT_TRUE(c.output().exact.isApprox(exact, 1e-12));
}

TEST(Controller, RavenGainsMatchTheSoftwareInJointSpace) {
  Eigen::MatrixXd kp, kd;
  ravenJointGains(kp, kd);
  // docs/design.md §3: about 454 N m/rad, 361 N m/rad, 57 000 N/m from the diagonal ratios alone; the
  // cable coupling adds a few per cent to the shoulder (elbow and insertion cables cross it).
  EXPECT_NEAR(kp(1, 1), 361.0 * (1 + 0.008077387 * 0.008077387 * 0.15 * 2158.6 * 2158.6 / (0.3 * 121.5 * 121.5)), 5.0);
  EXPECT_NEAR(kp(2, 2), 57000.0, 600.0);
  EXPECT_GT(kp(0, 0), 454.0);
  EXPECT_LT(kp(0, 0), 454.0 * 1.05);
  EXPECT_GT(kp(0, 1), 0.0);  // the cable coupling couples the joints
}

TEST(Controller, CartesianTargetFollowsTheThesisPathWithinTheLimits) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.target.kind = TargetConfig::Kind::Cartesian;
  Controller c(raven(), cfg);
  const double amplitude = c.target().usedAmplitude();
  EXPECT_GT(amplitude, 0.0);
  EXPECT_LE(amplitude, 0.078);
  const double leg = 2 * 4.0;  // two cycles of 4 s per axis
  gravcomp::Workspace<double, gravcomp::Dynamic> home_ws(raven());
  ASSERT_EQ(gravcomp::forwardKinematics(raven(), home_ws, Eigen::VectorXd(gravcomp::raven::home())), gravcomp::Status::Ok);
  const Eigen::Vector3d home_tool = gravcomp::toolPosition(raven(), home_ws);
  const double first = 1.0;  // the trajectory's clock starts at the first joint state
  for (double t : {first, first + 1.0, first + leg + 1.0, first + 2 * leg + 3.0}) {
    ASSERT_TRUE(answered(c, State(static_cast<std::int64_t>(t * 1e6), gravcomp::raven::home())));
    const double trajectory_time = t - first;
    const int axis = static_cast<int>(trajectory_time / leg);
    const Eigen::Vector3d q_target = c.output().target;
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
    EXPECT_EQ(gravcomp::forwardKinematics(raven(), ws, Eigen::VectorXd(q_target)), gravcomp::Status::Ok);
    const Eigen::Vector3d reached = gravcomp::toolPosition(raven(), ws);
    const Eigen::Vector3d wanted = c.output().tool_target;
    EXPECT_LT((reached - wanted).norm(), 2e-3) << t;  // IK tracks within a few iterations a tick
    // Each leg moves the tool target sinusoidally along one base axis: x, then y, then z.
    const double phase = 2.0 * M_PI * (trajectory_time - axis * leg) / 4.0;
    const double eased = gravcomp::control::cartesianLegEnvelope(trajectory_time - axis * leg, leg, 4.0);
    const Eigen::Vector3d expected = amplitude * std::sin(phase) * eased * Eigen::Vector3d::Unit(axis);
    EXPECT_LT((wanted - home_tool - expected).norm(), 1e-12) << "t = " << t << ": " << (wanted - home_tool).transpose();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(q_target[i], raven().lowerLimits()[i]);
      EXPECT_LE(q_target[i], raven().upperLimits()[i]);
    }
  }
}

// The legs are eased in and out: the target's position and velocity are continuous through the
// start and both changes of axis, and the velocity is the position's derivative.
TEST(Controller, CartesianTargetHasNoVelocityStepBetweenLegs) {
  gravcomp::control::TargetConfig t;
  t.kind = TargetConfig::Kind::Cartesian;
  t.home = gravcomp::raven::home();
  gravcomp::control::TargetGenerator target(raven(), t);
  Eigen::VectorXd q(3), qdot(3), q_before(3), qdot_before(3);
  const double dt = 1e-3;
  double worst_velocity_jump = 0.0, worst_derivative_mismatch = 0.0;
  target.at(0.0, q_before, qdot_before);
  EXPECT_LT(qdot_before.norm(), 1e-9) << "starts at rest";
  for (double time = dt; time < 3 * 8.0 + 0.5; time += dt) {
    target.at(time, q, qdot);
    worst_velocity_jump = std::max(worst_velocity_jump, (qdot - qdot_before).cwiseAbs().maxCoeff());
    worst_derivative_mismatch = std::max(worst_derivative_mismatch, ((q - q_before) / dt - 0.5 * (qdot + qdot_before)).cwiseAbs().maxCoeff());
    q_before = q;
    qdot_before = qdot;
  }
  // The path accelerates by a few rad/s^2 (a few mrad/s per ms); a step between legs was A w /
  // lever, about 1 rad/s.
  EXPECT_LT(worst_velocity_jump, 2e-2) << "rad/s per ms: no step";
  EXPECT_LT(worst_derivative_mismatch, 2e-3);
  EXPECT_DOUBLE_EQ(gravcomp::control::cartesianLegEnvelope(0.0, 8.0, 4.0), 0.0);
  EXPECT_DOUBLE_EQ(gravcomp::control::cartesianLegEnvelope(1.0, 8.0, 4.0), 1.0) << "the first peak keeps the full amplitude";
  EXPECT_DOUBLE_EQ(gravcomp::control::cartesianLegEnvelope(7.0, 8.0, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(gravcomp::control::cartesianLegEnvelope(8.0, 8.0, 4.0), 0.0);
}

TEST(Controller, GapReportIsFlaggedAndRemembered) {
  Controller c(raven(), config(Mode::PD_DG));
  c.reportGap(250000);
  EXPECT_TRUE(has(c, flag::kPlantGap));
  EXPECT_EQ(c.output().longest_gap_us, 250000);
  c.reportGap(100000);
  EXPECT_EQ(c.output().longest_gap_us, 250000);
}

TEST(Controller, BadConfigurationsAreRefusedAtConstruction) {
  const auto refused = [](auto change) {
    ControllerConfig cfg = config(Mode::PD_DG);
    change(cfg);
    try {
      Controller c(raven(), cfg);
    } catch (const ConfigError&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.kp.resize(2, 2); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.kd(0, 0) = std::nan(""); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.max_torque[1] = 0; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.max_velocity = Eigen::Vector3d(1, -1, 1); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.limit_margin_m = -0.1; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.clock.step_slack = 0; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.clock.rate_tolerance = std::nan(""); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.clock.takeover_silence = -1; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.clock.confirm_states = 0; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.accel.lowpass_hz = 1e300; }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.transmission = 1e-308 * Eigen::Matrix3d::Identity(); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.accel.stale_after = std::nan(""); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.transmission = Eigen::Matrix3d::Zero(); }));
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.max_motor_torque = Eigen::Vector3d::Ones(); }));  // no transmission
  EXPECT_TRUE(refused([](ControllerConfig& c) { c.target.home = Eigen::Vector2d::Zero(); }));
  EXPECT_FALSE(refused([](ControllerConfig&) {}));
}
}  // namespace

namespace {
// Bounded by what the robot can do: the limits default to the arm's own, commands are clipped to
// them, and joint states no real arm could be in are rejected and counted, with no command.
TEST(Controller, TorqueLimitsDefaultToTheArmsOwn) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  Controller c(raven(), cfg);
  // Far from home: PD asks for far more than the RAVEN's 24 N m, 21 N m and 380 N.
  ASSERT_TRUE(answered(c, State(1000, Eigen::Vector3d(0.1, 1.0, 0.25))));
  EXPECT_TRUE(has(c, flag::kSaturated));
  const Eigen::Vector3d limits = raven().effortLimits();
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(c.output().torque[i]), limits[i]) << i;
  EXPECT_EQ(std::abs(c.output().torque[0]), 24.0);
  EXPECT_TRUE(c.config().max_torque.isApprox(limits));
}

TEST(Controller, AnArmWithoutEffortLimitsNeedsThemGiven) {
  gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  spec.joints[1].effort = std::numeric_limits<double>::infinity();
  const gravcomp::Chain<double, gravcomp::Dynamic> unbounded(spec);
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  EXPECT_THROW(Controller(unbounded, cfg), ConfigError);
}

TEST(Controller, MotorTorquesGoThroughTheTransmissionAndTheirLimits) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  cfg.transmission = gravcomp::raven::motorTransmission();
  Controller free_motors(raven(), cfg);
  ASSERT_TRUE(answered(free_motors, State(1000, kQ)));
  const Eigen::Vector3d joint = free_motors.output().torque, motor = free_motors.output().motor_torque;
  // Virtual work: tau_joint = T^T tau_motor.
  EXPECT_TRUE((cfg.transmission.transpose() * motor).isApprox(joint, 1e-12));
  // Motor limits at half of what this command needs: the whole command scales down to fit.
  cfg.max_motor_torque = 0.5 * motor.cwiseAbs().cwiseMax(1e-9);
  Controller limited(raven(), cfg);
  ASSERT_TRUE(answered(limited, State(1000, kQ)));
  EXPECT_TRUE(has(limited, flag::kSaturated));
  EXPECT_TRUE((limited.output().motor_torque.cwiseAbs().array() <= cfg.max_motor_torque.array() * (1 + 1e-12)).all());
  EXPECT_TRUE((cfg.transmission.transpose() * limited.output().motor_torque).isApprox(limited.output().torque, 1e-12));
  EXPECT_TRUE(limited.output().torque.isApprox(0.5 * joint, 1e-12)) << "scaled, direction kept";
}

// The table's first row: a finite but absurd position is rejected, counted and not answered; and
// whatever the gains and the state, no command exceeds the limits.
TEST(Controller, StatesNoArmCouldBeInAreRejectedAndCounted) {
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(1000, gravcomp::raven::home())));
  const Eigen::VectorXd before = c.output().torque;
  const auto rejected = [&](const State& s) {
    return tick(c, s) == TickVerdict::BeyondLimits && has(c, flag::kBeyondLimits) && c.output().torque == before;
  };
  EXPECT_TRUE(rejected(State(2000, Eigen::Vector3d(1e300, 1.5, 0.4)))) << "a finite but absurd position";
  EXPECT_TRUE(rejected(State(3000, Eigen::Vector3d(0.5, 1.5, 0.56 + 0.03)))) << "insertion 3 cm past its limit";
  EXPECT_TRUE(rejected(State(4000, gravcomp::raven::home(), Eigen::Vector3d(13.0, 0, 0))))
      << "faster than the bound (the shoulder's limit is 6 rad/s: twice that is the default bound)";
  EXPECT_TRUE(rejected(State(4000, gravcomp::raven::home(), Eigen::Vector3d(0, -1e200, 0))));
  EXPECT_EQ(c.output().counters.beyond_limits, 4);
  // Within the margin (0.2 rad, 2 cm) and the bound: answered.
  ASSERT_TRUE(answered(c, State(5000, Eigen::Vector3d(-0.15, 1.5, 0.575), Eigen::Vector3d(11.0, 0, 0))));
  EXPECT_EQ(c.output().counters.beyond_limits, 4);
}

TEST(Controller, NoCommandEverExceedsTheLimits) {
  // Absurd gains, every mode, states anywhere in the accepted region, sensors anywhere in range.
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  cfg.kp = Eigen::Matrix3d::Constant(1e300);
  cfg.kd = Eigen::Matrix3d::Constant(-1e300);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::SG, Mode::PD_EXACT}) {
    cfg.mode = mode;
    Controller c(raven(), cfg);
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d q, qdot, f, w;
      for (int i = 0; i < 3; ++i) {
        const double lo = raven().lowerLimits()[i] - 0.01, hi = raven().upperLimits()[i] + 0.01;
        q[i] = lo + (hi - lo) * unit(rng);
        qdot[i] = (2 * unit(rng) - 1) * c.config().max_velocity[i];
        f[i] = (2 * unit(rng) - 1) * 19.0;
        w[i] = (2 * unit(rng) - 1) * 30.0;
      }
      accel(c, 1000 * k, f);
      gyro(c, 1000 * k, w);
      ASSERT_TRUE(answered(c, State(1000 * k + 1, q, qdot)));
      ASSERT_TRUE(c.output().torque.allFinite());
      ASSERT_TRUE((c.output().torque.cwiseAbs().array() <= c.config().max_torque.array()).all()) << c.output().torque.transpose();
    }
  }
}
}  // namespace

namespace {
// The table's second row. Within one run the clock only goes forward: a state from the past is
// rejected and counted, and nothing resets (a replayed log on the live hub must not restart the
// controller); the target never jumps.
TEST(Controller, AStateFromThePastOfTheSameRunIsRejected) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.clock = RunClockSettings{};
  cfg.target.kind = TargetConfig::Kind::Cartesian;
  Controller c(raven(), cfg);
  std::int64_t t = 1000000;
  for (; t <= 2000000; t += 1000) ASSERT_TRUE(answered(c, State(t, gravcomp::raven::home()))) << t;
  t -= 1000;
  accel(c, t - 5000, kTilted);
  ASSERT_TRUE(answered(c, State(t + 1000, gravcomp::raven::home())));
  const Eigen::Vector3d target_before = c.output().target, torque_before = c.output().torque;
  EXPECT_EQ(tick(c, State(t + 1000 - 1000000, gravcomp::raven::home())), TickVerdict::BadTime) << "1 s in the past";
  EXPECT_TRUE(has(c, flag::kBadTime));
  EXPECT_EQ(c.output().counters.bad_time, 1);
  EXPECT_EQ(c.output().torque, torque_before) << "no command for it";
  // The next state goes on where the run was: the same gravity estimate, no jump of the target.
  ASSERT_TRUE(answered(c, State(t + 2000, gravcomp::raven::home())));
  EXPECT_FALSE(has(c, flag::kNoSensor));
  EXPECT_TRUE(c.output().gravity.isApprox(-kTilted, 1e-14));
  EXPECT_LT((c.output().target - target_before).norm(), 1e-3) << "the target moves 1 ms along its path, not back";
}

TEST(Controller, OneStateFromTheFarFutureChangesNothing) {
  ControllerConfig cfg = movingTargetWithTheRealClock();
  Controller c(raven(), cfg);
  for (std::int64_t t = 0; t <= 100000; t += 1000) ASSERT_TRUE(answered(c, State(t, gravcomp::raven::home())));
  const Eigen::Vector3d target_before = c.output().target;
  // Between two live states: one forged stamp, then three copies of another (a burst of copies
  // continues itself, but the live run is not silent, so it never takes over).
  EXPECT_EQ(tick(c, State(std::int64_t{1} << 62, gravcomp::raven::home()).at(100200)), TickVerdict::Unconfirmed);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(tick(c, State(INT64_MAX, gravcomp::raven::home()).at(100300 + k)), TickVerdict::Unconfirmed);
  // The live stream goes on, answered, and the forged candidates are discarded and counted.
  ASSERT_TRUE(answered(c, State(101000, gravcomp::raven::home())));
  EXPECT_EQ(c.output().counters.bad_time, 4);
  EXPECT_LT((c.output().target - target_before).norm(), 2e-3);
  for (std::int64_t t = 102000; t <= 200000; t += 1000) ASSERT_TRUE(answered(c, State(t, gravcomp::raven::home())));
}

TEST(Controller, ABurstOfCopiesOfAnotherRunNeverTakesOverALiveRobot) {
  ControllerConfig cfg = movingTargetWithTheRealClock();
  Controller c(raven(), cfg);
  accel(c, 0, kTilted);
  for (std::int64_t t = 0; t <= 200000; t += 1000) ASSERT_TRUE(answered(c, State(t, gravcomp::raven::home(), Eigen::Vector3d::Zero(), 42)));
  const Eigen::Vector3d target_before = c.output().target;
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(tick(c, State(5, kQ, Eigen::Vector3d::Zero(), 777).at(200100 + k)), TickVerdict::Unconfirmed);
  ASSERT_TRUE(answered(c, State(201000, gravcomp::raven::home(), Eigen::Vector3d::Zero(), 42)));
  EXPECT_EQ(c.output().run_id, 42);
  EXPECT_FALSE(has(c, flag::kNoSensor)) << "nothing was reset";
  EXPECT_LT((c.output().target - target_before).norm(), 2e-3) << "the target did not jump";
  EXPECT_EQ(c.output().counters.bad_time, 10);
}

TEST(Controller, OneForgedStepForwardLocksTheRobotOutForAFewStatesAtMost) {
  // A forged state of the live run as far ahead as the clock lets it be (14 ms, 0.5 ms after the
  // last): the next live states are older than it, and three of them in a row take the track back.
  ControllerConfig cfg = movingTargetWithTheRealClock();
  Controller c(raven(), cfg);
  for (std::int64_t t = 0; t <= 100000; t += 1000) ASSERT_TRUE(answered(c, State(t, gravcomp::raven::home())));
  const Eigen::Vector3d target_before = c.output().target;
  ASSERT_TRUE(answered(c, State(114000, gravcomp::raven::home()).at(100500))) << "well-formed and in the window: trusted";
  const double fastest = Eigen::Vector3d(0.1, 0.1, 0.01).norm() * 2 * M_PI / cfg.target.period;  // rad/s
  EXPECT_LE((c.output().target - target_before).norm(), 1.01 * fastest * cfg.clock.max_trajectory_step)
      << "the trajectory moved by at most max_trajectory_step";
  EXPECT_EQ(tick(c, State(101000, gravcomp::raven::home())), TickVerdict::BadTime);
  EXPECT_EQ(tick(c, State(102000, gravcomp::raven::home())), TickVerdict::BadTime);
  ASSERT_TRUE(answered(c, State(103000, gravcomp::raven::home())));
  int answered_after = 0;
  for (std::int64_t t = 104000; t <= 1104000; t += 1000) answered_after += answered(c, State(t, gravcomp::raven::home()));
  EXPECT_EQ(answered_after, 1001);
}

TEST(Controller, AReplayedOldRunInterleavedWithTheLiveOneNeverTakesOver) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.clock = RunClockSettings{};
  Controller c(raven(), cfg);
  accel(c, 0, kTilted);
  int answered_live = 0;
  for (int k = 0; k < 100; ++k) {
    answered_live += answered(c, State(1000 * k, gravcomp::raven::home(), Eigen::Vector3d::Zero(), 11));
    EXPECT_NE(tick(c, State(5000000 + 1000 * k, Eigen::Vector3d(0.3, 1.2, 0.4), Eigen::Vector3d::Zero(), 99).at(1000 * k + 500)),
              TickVerdict::Commanded);
    accel(c, 1000 * k + 500, kTilted);
  }
  EXPECT_EQ(answered_live, 100);
  EXPECT_EQ(c.output().run_id, 11);
  EXPECT_FALSE(has(c, flag::kNoSensor)) << "the estimators were never reset";
  EXPECT_EQ(c.output().counters.bad_time, 99) << "each interrupted candidate is counted (the last is still pending)";
}

TEST(Controller, ARobotThatPausedIsFollowedWhenItResumes) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.clock = RunClockSettings{};
  Controller c(raven(), cfg);
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  // Paused for 5 s on both clocks: the step is what the controller's clock allows.
  ASSERT_TRUE(answered(c, State(5001000, kQ)));
  ASSERT_TRUE(answered(c, State(5002000, kQ)));
  EXPECT_EQ(c.output().counters.bad_time, 0);
}

TEST(Controller, ARepeatedStateGetsTheSameAnswer) {
  Controller c(raven(), config(Mode::PD_DG));
  accel(c, 0, kTilted);
  ASSERT_TRUE(answered(c, State(1000, kQ)));
  const Eigen::VectorXd first = c.output().torque;
  accel(c, 1500, Eigen::Vector3d(0, 0, 9.81));
  EXPECT_EQ(tick(c, State(1000, kQ)), TickVerdict::Repeated);
  EXPECT_EQ(c.output().torque, first);
  EXPECT_TRUE(commands(TickVerdict::Repeated));
  EXPECT_FALSE(commands(TickVerdict::Unconfirmed));
}
}  // namespace

namespace {
// screen(): the checks a receiving thread makes before its hand-off, so that a burst of bad
// states counts every one even though the hand-off keeps only the newest.
TEST(Controller, ScreeningOnTheReceivingThreadCountsEveryBadStateOfABurst) {
  Controller c(raven(), config(Mode::PD_DG));
  ASSERT_TRUE(answered(c, State(5000, kQ)));
  std::thread receiver([&] {
    for (int k = 0; k < 30; ++k) EXPECT_EQ(c.screen(State(6000 + k, Eigen::Vector3d(1e300, 1.5, 0.4)).view()), TickVerdict::BeyondLimits);
    // Stamps are tick()'s to judge: it knows the run it follows.
    EXPECT_EQ(c.screen(State(4000, kQ).view()), TickVerdict::Commanded);
    EXPECT_EQ(c.screen(State(4000, kQ, Eigen::Vector3d::Zero(), 9).view()), TickVerdict::Commanded);
    EXPECT_EQ(c.screen(State(7000, kQ).view()), TickVerdict::Commanded);
  });
  receiver.join();
  ASSERT_TRUE(answered(c, State(7000, kQ)));
  EXPECT_EQ(c.output().counters.beyond_limits, 30);
  EXPECT_EQ(c.output().counters.bad_time, 0);
  EXPECT_TRUE(has(c, flag::kBeyondLimits));
}
}  // namespace
