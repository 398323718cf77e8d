// The controller's tick against the library and against its sensor rules, message by message.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "controller.hpp"
#include "gains.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

namespace {
using namespace gravcomp::controller;
using Status = gravcomp_lcm::lcmt_controller_status;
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
  return c;
}

gravcomp_lcm::lcmt_joint_state state(std::int64_t utime, const Eigen::Vector3d& q) {
  gravcomp_lcm::lcmt_joint_state s{};
  s.utime = utime;
  s.num_joints = 3;
  for (int i = 0; i < 3; ++i) s.position[i] = q[i];
  return s;
}

gravcomp_lcm::lcmt_accelerometer accel(std::int64_t utime, const Eigen::Vector3d& f) {
  gravcomp_lcm::lcmt_accelerometer a{};
  a.utime = utime;
  for (int k = 0; k < 3; ++k) a.specific_force[k] = f[k];
  a.magnitude = f.norm();
  return a;
}

Eigen::Vector3d gravityOf(const Status& s) { return Eigen::Vector3d(s.gravity[0], s.gravity[1], s.gravity[2]); }
Eigen::Vector3d term(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

const Eigen::Vector3d kTilted(0.0, 9.81 * std::sin(0.35), 9.81 * std::cos(0.35));  // base tilted 0.35 rad about x
const Eigen::Vector3d kQ(0.4, 1.4, 0.35);

TEST(ControllerCore, WithoutASensorUsesLevelGravityAndSaysSo) {
  Controller c(raven(), config(Mode::PD_DG));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  ASSERT_TRUE(c.tick(state(0, kQ), 0, cmd, st));
  EXPECT_TRUE(gravityOf(st).isApprox(gravcomp::levelGravity()));
  EXPECT_TRUE(st.flags & Status::FLAG_NO_SENSOR);
  EXPECT_EQ(st.sensor_age, -1.0);
  EXPECT_TRUE(term(st.dg).isApprox(term(st.sg), 1e-14));
}

TEST(ControllerCore, EveryModeComputesEveryTermAndAppliesItsOwn) {
  const Eigen::Vector3d g = -kTilted;
  Eigen::Vector3d dg, sg;
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  Eigen::VectorXd tmp(3);
  EXPECT_EQ(gravcomp::compensation(raven(), ws, Eigen::VectorXd(kQ), g, tmp), gravcomp::Status::Ok);
  dg = tmp;
  EXPECT_EQ(gravcomp::compensation(raven(), ws, Eigen::VectorXd(kQ), gravcomp::levelGravity(), tmp), gravcomp::Status::Ok);
  sg = tmp;
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::SG, Mode::PD_EXACT}) {
    SCOPED_TRACE(modeName(mode));
    Controller c(raven(), config(mode));
    c.onAccelerometer(accel(0, kTilted));
    gravcomp_lcm::lcmt_torque_command cmd{};
    Status st{};
    ASSERT_TRUE(c.tick(state(1000, kQ), 5, cmd, st));
    EXPECT_TRUE(term(st.dg).isApprox(dg, 1e-12));
    EXPECT_TRUE(term(st.sg).isApprox(sg, 1e-12));
    EXPECT_TRUE(term(st.exact).isApprox(dg, 1e-12));  // no gyro: no rotation
    // PD: K (home - q) with qdot = 0
    Eigen::MatrixXd kp, kd;
    ravenJointGains(kp, kd);
    EXPECT_TRUE(term(st.pd).isApprox(kp * (gravcomp::raven::home() - kQ), 1e-12));
    const Eigen::Vector3d pd = term(st.pd);
    const Eigen::Vector3d expected = mode == Mode::PD ? pd : mode == Mode::PD_SG ? Eigen::Vector3d(pd + sg)
                                   : mode == Mode::DG ? dg : mode == Mode::SG ? sg : Eigen::Vector3d(pd + dg);
    EXPECT_TRUE(term(cmd.torque).isApprox(expected, 1e-12));
    EXPECT_TRUE(term(st.total).isApprox(expected, 1e-12));
    EXPECT_EQ(cmd.state_utime, 1000);
    EXPECT_EQ(st.mode, static_cast<std::int8_t>(mode));
  }
}

TEST(ControllerCore, StaleReadingHoldsThenRampsToLevel) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.accel.stale_after = 0.1;
  cfg.accel.ramp_time = 1.0;
  Controller c(raven(), cfg);
  c.onAccelerometer(accel(0, kTilted));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  c.tick(state(50000, kQ), 0, cmd, st);  // 50 ms old: fresh
  EXPECT_TRUE(gravityOf(st).isApprox(-kTilted, 1e-14));
  EXPECT_EQ(st.flags & (Status::FLAG_SENSOR_STALE | Status::FLAG_GRAVITY_RAMP), 0);
  EXPECT_NEAR(st.sensor_age, 0.05, 1e-12);
  c.tick(state(600000, kQ), 0, cmd, st);  // 0.6 s: half way down the ramp
  EXPECT_TRUE(st.flags & Status::FLAG_SENSOR_STALE);
  EXPECT_TRUE(st.flags & Status::FLAG_GRAVITY_RAMP);
  EXPECT_TRUE(gravityOf(st).isApprox(0.5 * (-kTilted) + 0.5 * gravcomp::levelGravity(), 1e-12));
  c.tick(state(2000000, kQ), 0, cmd, st);  // past the ramp: level
  EXPECT_TRUE(gravityOf(st).isApprox(gravcomp::levelGravity(), 1e-14));
  EXPECT_TRUE(st.flags & Status::FLAG_SENSOR_STALE);
  EXPECT_FALSE(st.flags & Status::FLAG_GRAVITY_RAMP);
  c.onAccelerometer(accel(2000000, kTilted));  // a fresh reading brings it back
  c.tick(state(2001000, kQ), 0, cmd, st);
  EXPECT_TRUE(gravityOf(st).isApprox(-kTilted, 1e-14));
  EXPECT_EQ(st.flags & Status::FLAG_SENSOR_STALE, 0);
}

TEST(ControllerCore, BadReadingsAreRejectedCountedAndNeverApplied) {
  Controller c(raven(), config(Mode::PD_DG));
  c.onAccelerometer(accel(0, kTilted));
  c.onAccelerometer(accel(1000, Eigen::Vector3d(std::nan(""), 0, 9.81)));
  c.onAccelerometer(accel(2000, Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())));
  c.onAccelerometer(accel(3000, Eigen::Vector3d(0, 25.0, 9.81)));  // beyond the +-2 g range
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  ASSERT_TRUE(c.tick(state(4000, kQ), 0, cmd, st));
  EXPECT_EQ(st.rejected_nan, 2);
  EXPECT_EQ(st.rejected_range, 1);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_NAN);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_RANGE);
  EXPECT_TRUE(gravityOf(st).isApprox(-kTilted, 1e-14));  // the last good reading
  EXPECT_NEAR(st.sensor_age, 0.004, 1e-12);
  c.tick(state(5000, kQ), 0, cmd, st);
  EXPECT_EQ(st.flags & (Status::FLAG_REJECTED_NAN | Status::FLAG_REJECTED_RANGE), 0);  // flags are per tick
  EXPECT_EQ(st.rejected_nan, 2);                                                       // counters are not
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(cmd.torque[i]));
}

TEST(ControllerCore, WrongJointCountOrNonFiniteStateIsRejected) {
  Controller c(raven(), config(Mode::PD_DG));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  auto wrong = state(0, kQ);
  wrong.num_joints = 2;
  EXPECT_FALSE(c.tick(wrong, 0, cmd, st));
  EXPECT_EQ(st.rejected_size, 1);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_SIZE);
  EXPECT_EQ(c.lastRejectedJointCount(), 2);
  auto nan = state(0, kQ);
  nan.velocity[1] = std::nan("");
  EXPECT_FALSE(c.tick(nan, 0, cmd, st));
  EXPECT_EQ(st.rejected_size, 1);
  EXPECT_EQ(st.rejected_nan, 1);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_NAN);
  c.onMalformedState();
  EXPECT_TRUE(c.tick(state(1000, kQ), 0, cmd, st));
  EXPECT_EQ(st.rejected_size, 2);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_SIZE);
}

TEST(ControllerCore, ReadingsStampedAheadOfTheStatesAreRejected) {
  // A reading from the future could never go stale: it is refused, counted and flagged.
  Controller c(raven(), config(Mode::PD_DG));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  c.tick(state(1000000, kQ), 0, cmd, st);
  c.onAccelerometer(accel(100000000000LL, kTilted));
  gravcomp_lcm::lcmt_gyro gyro{};
  gyro.utime = 100000000000LL;
  c.onGyro(gyro);
  c.tick(state(1001000, kQ), 0, cmd, st);
  EXPECT_EQ(st.rejected_time, 2);
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_TIME);
  EXPECT_TRUE(st.flags & Status::FLAG_NO_SENSOR);
  EXPECT_TRUE(gravityOf(st).isApprox(gravcomp::levelGravity()));
}

TEST(ControllerCore, APlantRestartForgetsTheOldReadings) {
  Controller c(raven(), config(Mode::PD_DG));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  c.onAccelerometer(accel(5000000, kTilted));
  c.tick(state(5000000, kQ), 0, cmd, st);
  EXPECT_TRUE(gravityOf(st).isApprox(-kTilted, 1e-14));
  gravcomp_lcm::lcmt_joint_state restarted = state(0, kQ);  // a new run id: the plant started again
  restarted.run_id = 7;
  EXPECT_TRUE(c.tick(restarted, 0, cmd, st));
  EXPECT_EQ(cmd.run_id, 7) << "commands carry the run id of the state they answer";
  EXPECT_TRUE(st.flags & Status::FLAG_NO_SENSOR);
  c.onAccelerometer(accel(1000, Eigen::Vector3d(0, 0, 9.81)));
  restarted.utime = 2000;
  c.tick(restarted, 0, cmd, st);
  EXPECT_FALSE(st.flags & Status::FLAG_NO_SENSOR);
  EXPECT_TRUE(gravityOf(st).isApprox(gravcomp::levelGravity(), 1e-14));
}

TEST(ControllerCore, LowPassFilterFollowsAFirstOrderLag) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.accel.lowpass_hz = 5.0;
  Controller c(raven(), cfg);
  const double tau = 1.0 / (2 * M_PI * 5.0), dt = 0.01;
  Eigen::Vector3d expected = Eigen::Vector3d(0, 0, 9.81);
  c.onAccelerometer(accel(0, expected));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  for (int k = 1; k <= 20; ++k) {
    c.onAccelerometer(accel(k * 10000, kTilted));
    expected += dt / (tau + dt) * (kTilted - expected);
    c.tick(state(k * 10000, kQ), 0, cmd, st);
    EXPECT_TRUE(gravityOf(st).isApprox(-expected, 1e-12)) << k;
  }
  EXPECT_GT((gravityOf(st) + kTilted).norm(), 1e-4);  // still lagging after 0.2 s (about 6 tau)...
  EXPECT_LT((gravityOf(st) + kTilted).norm(), 0.05 * kTilted.norm());  // ...but nearly there
}

TEST(ControllerCore, ExactModeUsesTheGyroRateAndItsDerivative) {
  ControllerConfig cfg = config(Mode::PD_EXACT);
  cfg.accel.position = Eigen::Vector3d(0.1, 0.0, -0.05);
  Controller c(raven(), cfg);
  c.onAccelerometer(accel(0, kTilted));
  gravcomp_lcm::lcmt_gyro g1{}, g2{};
  g1.utime = 0;
  g1.angular_velocity[0] = 0.5;
  g2.utime = 10000;
  g2.angular_velocity[0] = 0.6;
  c.onGyro(g1);
  c.onGyro(g2);
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  c.tick(state(10000, kQ), 0, cmd, st);
  EXPECT_FALSE(st.flags & Status::FLAG_NO_GYRO);
  gravcomp::BaseMotionState<double> base;
  base.specific_force = kTilted;
  base.sensor_position = cfg.accel.position;
  base.angular_velocity = Eigen::Vector3d(0.6, 0, 0);
  base.angular_acceleration = Eigen::Vector3d(10.0, 0, 0);  // (0.6 - 0.5) / 0.01 s
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
  Eigen::VectorXd exact(3);
  EXPECT_EQ(gravcomp::exactCompensation(raven(), ws, Eigen::VectorXd(kQ), base, exact), gravcomp::Status::Ok);
  EXPECT_TRUE(term(st.exact).isApprox(exact, 1e-12));
  EXPECT_TRUE(term(cmd.torque).isApprox(term(st.pd) + exact, 1e-12));
}

TEST(ControllerCore, RavenGainsMatchTheSoftwareInJointSpace) {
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

TEST(ControllerCore, CartesianTargetFollowsTheSeedPathWithinTheLimits) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.target.kind = TargetConfig::Kind::Cartesian;
  Controller c(raven(), cfg);
  const double amplitude = c.target().usedAmplitude();
  EXPECT_GT(amplitude, 0.0);
  EXPECT_LE(amplitude, 0.078);
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  const double leg = 2 * 4.0;  // two cycles of 4 s per axis
  gravcomp::Workspace<double, gravcomp::Dynamic> home_ws(raven());
  ASSERT_EQ(gravcomp::forwardKinematics(raven(), home_ws, Eigen::VectorXd(gravcomp::raven::home())), gravcomp::Status::Ok);
  const Eigen::Vector3d home_tool = gravcomp::toolPosition(raven(), home_ws);
  const double first = 1.0;  // the trajectory's clock starts at the first joint state
  for (double t : {first, first + 1.0, first + leg + 1.0, first + 2 * leg + 3.0}) {
    c.tick(state(static_cast<std::int64_t>(t * 1e6), gravcomp::raven::home()), 0, cmd, st);
    const double trajectory_time = t - first;
    const int axis = static_cast<int>(trajectory_time / leg);
    const Eigen::Vector3d q_target = term(st.target);
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(raven());
    EXPECT_EQ(gravcomp::forwardKinematics(raven(), ws, Eigen::VectorXd(q_target)), gravcomp::Status::Ok);
    const Eigen::Vector3d reached = gravcomp::toolPosition(raven(), ws);
    const Eigen::Vector3d wanted = term(st.tool_target);
    EXPECT_LT((reached - wanted).norm(), 2e-3) << t;  // IK tracks within a few iterations a tick
    // Each leg moves the tool target sinusoidally along one base axis: x, then y, then z.
    const double phase = 2.0 * M_PI * (trajectory_time - axis * leg) / 4.0;
    const Eigen::Vector3d expected = amplitude * std::sin(phase) * Eigen::Vector3d::Unit(axis);
    EXPECT_LT((wanted - home_tool - expected).norm(), 1e-12) << "t = " << t << ": " << (wanted - home_tool).transpose();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(q_target[i], raven().lowerLimits()[i]);
      EXPECT_LE(q_target[i], raven().upperLimits()[i]);
    }
  }
}

TEST(ControllerCore, GapReportIsFlaggedAndRemembered) {
  Controller c(raven(), config(Mode::PD_DG));
  Status st{};
  c.reportGap(0, 250000, st);
  EXPECT_TRUE(st.flags & Status::FLAG_PLANT_GAP);
  EXPECT_EQ(st.longest_plant_gap, 250000);
  c.reportGap(0, 100000, st);
  EXPECT_EQ(st.longest_plant_gap, 250000);
}
}  // namespace

namespace {
// Bounded by what the robot can do: the limits default to the arm's own, commands are clipped to
// them, and joint states no real arm could be in are rejected and counted, with no command.
TEST(ControllerCore, TorqueLimitsDefaultToTheArmsOwn) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  Controller c(raven(), cfg);
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  // Far from home: PD asks for far more than the RAVEN's 24 N m, 21 N m and 380 N.
  ASSERT_TRUE(c.tick(state(1000, Eigen::Vector3d(0.1, 1.0, 0.25)), 0, cmd, st));
  EXPECT_TRUE(st.flags & Status::FLAG_SATURATED);
  const Eigen::Vector3d limits = raven().effortLimits();
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(cmd.torque[i]), limits[i]) << i;
  EXPECT_EQ(std::abs(cmd.torque[0]), 24.0);
}

TEST(ControllerCore, AnArmWithoutEffortLimitsNeedsThemGiven) {
  gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  spec.joints[1].effort = std::numeric_limits<double>::infinity();
  const gravcomp::Chain<double, gravcomp::Dynamic> unbounded(spec);
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.max_torque.resize(0);
  EXPECT_THROW(Controller(unbounded, cfg), std::runtime_error);
}

TEST(ControllerCore, StatesNoArmCouldBeInAreRejectedAndCounted) {
  Controller c(raven(), config(Mode::PD_DG));
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  ASSERT_TRUE(c.tick(state(1000, gravcomp::raven::home()), 0, cmd, st));
  const auto rejected = [&](const gravcomp_lcm::lcmt_joint_state& s) {
    cmd = {};
    const bool answered = c.tick(s, 0, cmd, st);
    return !answered && (st.flags & Status::FLAG_REJECTED_LIMITS) && cmd.num_joints == 0;
  };
  EXPECT_TRUE(rejected(state(2000, Eigen::Vector3d(1e300, 1.5, 0.4)))) << "a finite but absurd position";
  EXPECT_TRUE(rejected(state(3000, Eigen::Vector3d(0.5, 1.5, 0.56 + 0.03)))) << "insertion 3 cm past its limit";
  gravcomp_lcm::lcmt_joint_state fast = state(4000, gravcomp::raven::home());
  fast.velocity[0] = 13.0;  // the shoulder's limit is 6 rad/s: twice that is the default bound
  EXPECT_TRUE(rejected(fast)) << "faster than the bound";
  EXPECT_EQ(st.rejected_limits, 3);
  // Within the margin (0.2 rad, 2 cm) and the bound: answered.
  gravcomp_lcm::lcmt_joint_state near = state(5000, Eigen::Vector3d(-0.15, 1.5, 0.575));
  near.velocity[0] = 11.0;
  EXPECT_TRUE(c.tick(near, 0, cmd, st));
  EXPECT_EQ(st.rejected_limits, 3);
}
}  // namespace

namespace {
// Within one run the clock only goes forward: a state from the past is rejected and counted, and
// nothing resets (a replayed log on the live hub must not restart the controller).
TEST(ControllerCore, AStateFromThePastOfTheSameRunIsRejected) {
  ControllerConfig cfg = config(Mode::PD_DG);
  cfg.target.kind = TargetConfig::Kind::Cartesian;
  Controller c(raven(), cfg);
  gravcomp_lcm::lcmt_torque_command cmd{};
  Status st{};
  ASSERT_TRUE(c.tick(state(1000000, gravcomp::raven::home()), 0, cmd, st));
  ASSERT_TRUE(c.tick(state(2000000, gravcomp::raven::home()), 0, cmd, st));
  c.onAccelerometer(accel(1995000, kTilted));
  const Eigen::Vector3d target_before = term(st.target);
  EXPECT_FALSE(c.tick(state(1000000, gravcomp::raven::home()), 0, cmd, st)) << "1 s in the past";
  EXPECT_TRUE(st.flags & Status::FLAG_REJECTED_TIME);
  EXPECT_EQ(st.rejected_time, 1);
  // The next state goes on where the run was: the same gravity estimate, no jump of the target.
  ASSERT_TRUE(c.tick(state(2001000, gravcomp::raven::home()), 0, cmd, st));
  EXPECT_FALSE(st.flags & Status::FLAG_NO_SENSOR);
  EXPECT_TRUE(gravityOf(st).isApprox(-kTilted, 1e-14));
  EXPECT_LT((term(st.target) - target_before).norm(), 1e-3) << "the target moves 1 ms along its path, not back";
}
}  // namespace
