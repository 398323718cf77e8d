// Proof that gravcomp::control allocates nothing per tick: readings offered, states ticked (taken,
// rejected, repeated, unconfirmed), gaps reported, metrics added, in every mode and target, with a
// transmission and motor limits. A counting global operator new sees every allocation of this
// program; it is armed only around the ticks.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "gravcomp/control.hpp"
#include "gravcomp/gravcomp.hpp"


namespace {
using namespace gravcomp::control;

using Armed = gravcomp::testing::AllocationWatch;

TEST(ControlAllocation, TheCounterSeesAllocations) {
  EXPECT_TRUE(gravcomp::testing::countsAllocations());
}

TEST(ControlAllocation, EveryPathOfATickAllocatesNothing) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  for (Mode mode : {Mode::PD, Mode::PD_SG, Mode::PD_DG, Mode::DG, Mode::SG, Mode::PD_EXACT}) {
    for (auto kind : {TargetConfig::Kind::Hold, TargetConfig::Kind::Cartesian, TargetConfig::Kind::JointSine, TargetConfig::Kind::JointWaypoints}) {
      SCOPED_TRACE(modeName(mode));
      ControllerConfig config;
      config.mode = mode;
      ravenJointGains(config.kp, config.kd);
      config.target.home = gravcomp::raven::home();
      config.target.kind = kind;
      config.target.sine_amplitude = Eigen::Vector3d(0.1, 0.1, 0.01);
      config.target.waypoints = {Eigen::Vector4d(0, 0.5, 1.5, 0.4), Eigen::Vector4d(0.02, 0.6, 1.4, 0.42)};
      config.accel.lowpass_hz = 10.0;
      config.transmission = gravcomp::raven::motorTransmission();
      config.max_motor_torque = Eigen::Vector3d(0.1, 0.1, 0.1);
      Controller controller(chain, config);
      RunMetrics metrics(3, 0.0);

      // The states, prepared before arming: a run, with bad ones on the way.
      std::vector<Eigen::VectorXd> positions, velocities;
      for (int k = 0; k < 60; ++k) {
        positions.push_back(gravcomp::raven::home() + Eigen::Vector3d::Constant(0.001 * k));
        velocities.push_back(Eigen::Vector3d(0.01 * k, 0, 0));
      }
      positions[7][0] = std::nan("");  // rejected: NaN
      positions[9][0] = 1e300;         // rejected: limits
      const Eigen::VectorXd two = Eigen::VectorXd::Zero(2);
      long commanded = 0;
      gravcomp::testing::AllocationCounts counts;
      {
        Armed armed;
        for (int k = 0; k < 60; ++k) {
          const std::int64_t utime = k * 1000;
          (void)controller.offerAccelerometer(utime, Eigen::Vector3d(0.0, 0.5, 9.8));
          (void)controller.offerAccelerometer(utime, Eigen::Vector3d(std::nan(""), 0.5, 9.8));
          (void)controller.offerGyro(utime, Eigen::Vector3d(0.01 * k, 0, 0));
          const std::int64_t run = k < 50 ? 1 : 2;  // a restart at k = 50, after a silence, followed at k = 55
          const std::int64_t arrival = k < 50 ? utime : 400000 + (k - 50) * 50000;
          const TickVerdict verdict = controller.tick(JointState{utime, run, positions[k], velocities[k]}, arrival);
          if (commands(verdict)) {
            ++commanded;
            metrics.add(controller.output());
          }
          if (k == 20) (void)controller.tick(JointState{utime, run, positions[k], velocities[k]}, arrival);        // a repeat
          if (k == 30) (void)controller.tick(JointState{utime - 500, run, positions[k], velocities[k]}, arrival);  // older
          if (k == 40) (void)controller.tick(JointState{utime, run, two, two}, arrival);                       // wrong size
          if (k == 45) controller.reportGap(70000);
        }
        counts = armed.stop();
      }
      EXPECT_EQ(counts.total(), 0) << counts.news << " new, " << counts.mallocs << " malloc";
      EXPECT_EQ(commanded, 53);
      EXPECT_EQ(controller.output().counters.beyond_limits, 1);
      EXPECT_EQ(controller.output().counters.non_finite_input, 61);
      EXPECT_EQ(controller.output().counters.bad_time, 1);
      EXPECT_EQ(controller.output().counters.size_mismatch, 1);
    }
  }
}
}  // namespace
