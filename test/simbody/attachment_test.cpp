// Tool changes in SimbodyPlant (PlantOptions::attachments): a payload welded to its link is real
// mass. Against the core's gravity of the same point mass (Chain::setPayload, another code path
// from another library's formulas): the arm held with the core's torques stays still through an
// attach and a detach, and the plant's attachedHoldTorque() is the payload's share of the holding
// torque, on a level and on a tilted base, at the tool and on a named link.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/simbody/plant.hpp"
#include "gravcomp/urdf.hpp"

namespace {
using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::simbody::Attachment;
using gravcomp::simbody::PlantOptions;
using gravcomp::simbody::SimbodyPlant;

const std::string kRaven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
constexpr double kInfinity = std::numeric_limits<double>::infinity();

Attachment attachment(double on, double off, const std::string& where, double mass, const Eigen::Vector3d& com) {
  Attachment a;
  a.attach_time = on;
  a.detach_time = off;
  a.where = where;
  a.mass = mass;
  a.com = com;
  return a;
}

// The core's gravity torque of `mass` at `com` on chain link `link`, with apparent gravity g (base frame).
Eigen::VectorXd payloadTorque(int link, double mass, const Eigen::Vector3d& com, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfFile(kRaven);
  Chain<double, Dynamic> bare(spec), loaded(spec);
  EXPECT_EQ(loaded.setPayload(link, mass, com), gravcomp::Status::Ok);
  return gravcomp::compensation(loaded, q, g) - gravcomp::compensation(bare, q, g);
}

TEST(Attachments, ARealMassAtTheToolFromItsAttachToItsDetach) {
  const auto still = gravcomp::simbody::parseMotion("still");
  PlantOptions options;
  options.accuracy = 1e-9;
  options.attachments = {attachment(0.5, 1.5, "tool", 0.25, Eigen::Vector3d::Zero())};
  SimbodyPlant plant(kRaven, still, options);
  gravcomp::simbody::SimbodyArm truth(kRaven, still);
  const Eigen::VectorXd q0 = gravcomp::raven::home();
  plant.reset(0.0, q0, Eigen::VectorXd::Zero(3));
  const Eigen::Vector3d tool_point = gravcomp::specFromUrdfFile(kRaven).tool_point;
  const Eigen::VectorXd payload = payloadTorque(2, 0.25, tool_point, q0, Eigen::Vector3d(0, 0, -gravcomp::kStandardGravity));
  ASSERT_GT(payload.norm(), 0.1);  // the payload matters at home
  double drift = 0.0;
  for (int tick = 0; tick < 2000; ++tick) {
    const double t = plant.time();
    const bool on = t >= 0.5 - 1e-9 && t < 1.5 - 1e-9;
    plant.step(truth.holdTorque(t, plant.positions()) + (on ? payload : Eigen::VectorXd::Zero(3)), 1e-3);
    EXPECT_EQ(plant.attached(0), on) << t;
    const Eigen::VectorXd expected = on ? payload : Eigen::VectorXd::Zero(3);
    if (tick % 100 == 50) {
      EXPECT_LT((plant.attachedHoldTorque() - expected).norm(), 1e-6 * payload.norm()) << t;
    }
    drift = std::max(drift, (plant.positions() - q0).cwiseAbs().maxCoeff());
  }
  // Held by exactly what the payload needs, the arm did not move through either change.
  EXPECT_LT(drift, 1e-6);
  EXPECT_EQ(plant.attachmentJoint(0), 2);
}

TEST(Attachments, OnANamedLinkWithItsCentreOfMassOnATiltedBase) {
  const auto tilt = gravcomp::simbody::parseMotion("tilt axis=[1,0.4,0] deg=15");
  PlantOptions options;
  const Eigen::Vector3d com(0.01, -0.02, 0.03);
  options.attachments = {attachment(0.0, kInfinity, "link2", 0.4, com)};
  SimbodyPlant plant(kRaven, tilt, options);
  const Eigen::VectorXd q = gravcomp::raven::home() + Eigen::Vector3d(0.2, -0.1, 0.02);
  plant.reset(1.0, q, Eigen::VectorXd::Zero(3));
  ASSERT_TRUE(plant.attached(0));
  EXPECT_EQ(plant.attachmentJoint(0), 1);
  const Eigen::Vector3d g = plant.base().pose.linear().transpose() * Eigen::Vector3d(0, 0, -gravcomp::kStandardGravity);
  const Eigen::VectorXd expected = payloadTorque(1, 0.4, com, q, g);
  EXPECT_LT((plant.attachedHoldTorque() - expected).norm(), 1e-9 * expected.norm());
  // A reset before the attach time takes it off again.
  PlantOptions later = options;
  later.attachments[0].attach_time = 2.0;
  SimbodyPlant waiting(kRaven, tilt, later);
  waiting.reset(1.0, q, Eigen::VectorXd::Zero(3));
  EXPECT_FALSE(waiting.attached(0));
  EXPECT_EQ(waiting.attachedHoldTorque().norm(), 0.0);
}

TEST(Attachments, WhatCannotBeAttachedIsRefused) {
  const auto still = gravcomp::simbody::parseMotion("still");
  const auto refused = [&](const Attachment& a) {
    PlantOptions options;
    options.attachments = {a};
    EXPECT_THROW(SimbodyPlant(kRaven, still, options), gravcomp::simbody::HarnessError) << a.where << " " << a.mass;
  };
  refused(attachment(0, kInfinity, "nowhere", 1.0, Eigen::Vector3d::Zero()));
  refused(attachment(0, kInfinity, "tool", 0.0, Eigen::Vector3d::Zero()));
  refused(attachment(0, kInfinity, "tool", NAN, Eigen::Vector3d::Zero()));
  refused(attachment(0, kInfinity, "tool", 1.0, Eigen::Vector3d(NAN, 0, 0)));
  refused(attachment(2, 1, "tool", 1.0, Eigen::Vector3d::Zero()));
  PlantOptions many;
  many.attachments.assign(gravcomp::simbody::kMaxAttachments + 1, attachment(0, kInfinity, "tool", 0.1, Eigen::Vector3d::Zero()));
  EXPECT_THROW(SimbodyPlant(kRaven, still, many), gravcomp::simbody::HarnessError);
}

}  // namespace
