// A tool change on the RAVEN, closed loop in process: the Simbody plant (rotors through the
// cable-coupled transmission) holds home on a base tilted 20 degrees, and a 250 g tool is welded
// to its tool point at t = 5 s; the controller is not told. Without estimation the PD term takes
// the tool's weight; with the payload term on, the estimate (mass, and the centre of mass across
// gravity) comes within 3 s of the first quiet second, the PD term's share falls back below 2 %,
// and the term never changes faster than its bound. A tool put on while the arm follows the
// Cartesian path is not applied until the arm is quiet.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/control/controller.hpp"
#include "gravcomp/control/raven_gains.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/simbody/closed_loop.hpp"
#include "gravcomp/simbody/plant.hpp"
#include "gravcomp/urdf.hpp"

namespace {
using gravcomp::control::ControllerConfig;
using gravcomp::control::PayloadState;
using gravcomp::control::PayloadTermConfig;

const std::string kRaven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
constexpr double kMass = 0.25, kAttach = 5.0;

struct Outcome {
  double pd_share = 0;            // RMS |pd| / RMS |torque| over the last second, every joint together
  double pd_share_before = 0;     // the same over the second before the tool change
  double mass = 0, first_good = -1;  // the applied mass at the end; when it was first within 5 %
  double fastest_change = 0;      // N m/s: the payload term's largest change per second
  double applied_while_moving = 0;
  PayloadState state = PayloadState::None;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
};

Outcome run(PayloadTermConfig::Mode mode, gravcomp::control::TargetConfig::Kind target, double seconds) {
  gravcomp::simbody::PlantOptions plant_options;
  plant_options.transmission = gravcomp::raven::motorTransmission();
  plant_options.rotor_inertia = Eigen::Vector3d::Constant(1.3e-5);
  gravcomp::simbody::Attachment tool;
  tool.attach_time = kAttach;
  tool.mass = kMass;
  plant_options.attachments = {tool};
  plant_options.accuracy = 1e-4;  // a closed loop's metrics agree to five digits with 1e-6
  plant_options.integrator = gravcomp::simbody::PlantOptions::Integrator::RungeKutta3;
  const auto motion = gravcomp::simbody::parseMotion("tilt axis=y deg=20");
  gravcomp::simbody::SimbodyPlant plant(kRaven, motion, plant_options);
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::specFromUrdfFile(kRaven));
  ControllerConfig config;
  gravcomp::control::ravenJointGains(config.kp, config.kd);
  config.transmission = gravcomp::raven::motorTransmission();
  config.target.home = gravcomp::raven::home();
  config.target.kind = target;
  config.payload.mode = mode;
  gravcomp::control::Controller controller(chain, config);
  plant.reset(0.0, config.target.home, Eigen::VectorXd::Zero(3));
  gravcomp::simbody::ClosedLoop loop(plant, controller, gravcomp::simbody::ClosedLoopOptions{});
  Outcome out;
  Eigen::VectorXd last_term = Eigen::VectorXd::Zero(3);
  double pd2 = 0, total2 = 0, pd2_before = 0, total2_before = 0;
  while (plant.time() < seconds) {
    if (!gravcomp::control::commands(loop.step())) continue;
    const auto& o = controller.output();
    const double t = plant.time();
    out.fastest_change = std::max(out.fastest_change, (o.payload - last_term).cwiseAbs().maxCoeff() / 1e-3);
    last_term = o.payload;
    if (std::abs(o.payload_mass - kMass) < 0.05 * kMass && out.first_good < 0) out.first_good = t;
    if (target == gravcomp::control::TargetConfig::Kind::Cartesian && plant.velocities().norm() > 0.01)
      out.applied_while_moving = std::max(out.applied_while_moving, std::abs(o.payload_mass));
    if (t > kAttach - 1.0 && t < kAttach) {
      pd2_before += o.pd.squaredNorm();
      total2_before += o.torque.squaredNorm();
    }
    if (t > seconds - 1.0) {
      pd2 += o.pd.squaredNorm();
      total2 += o.torque.squaredNorm();
    }
    out.state = o.payload_state;
    out.mass = o.payload_mass;
    out.com = o.payload_com;
  }
  out.pd_share = std::sqrt(pd2 / total2);
  out.pd_share_before = std::sqrt(pd2_before / total2_before);
  return out;
}

TEST(PayloadClosedLoop, AToolChangeOnTheRavenIsEstimatedAndTheDgTermHoldsItAgain) {
  using Kind = gravcomp::control::TargetConfig::Kind;
  const Outcome blind = run(PayloadTermConfig::Mode::Off, Kind::Hold, 10.0);
  EXPECT_LT(blind.pd_share_before, 0.01) << "the model is the plant's: DG holds alone";
  EXPECT_GT(blind.pd_share, 0.05) << "the tool's weight falls on the PD term";
  const Outcome estimated = run(PayloadTermConfig::Mode::On, Kind::Hold, 10.0);
  EXPECT_EQ(estimated.state, PayloadState::Applied);
  EXPECT_NEAR(estimated.mass, kMass, 0.05 * kMass);
  // The arm is quiet again within a second of the change; the estimate is good 3 s after that.
  EXPECT_GT(estimated.first_good, kAttach);
  EXPECT_LT(estimated.first_good, kAttach + 1.0 + 3.0);
  EXPECT_LT(estimated.pd_share, 0.02);
  EXPECT_LE(estimated.fastest_change, PayloadTermConfig{}.torque_rate * 1.0001);
  // The tool point's own z (along the insertion) lies along gravity only at some tilts; what is
  // determined is within 5 mm of the truth (the tool point itself, 0).
  EXPECT_LT(estimated.com.norm(), 0.005);
}

TEST(PayloadClosedLoop, AToolPutOnDuringTheCartesianPathWaitsForTheArmToBeQuiet) {
  const Outcome moving = run(PayloadTermConfig::Mode::On, gravcomp::control::TargetConfig::Kind::Cartesian, 7.0);
  EXPECT_EQ(moving.applied_while_moving, 0.0);
}

}  // namespace
