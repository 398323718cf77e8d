// A whole control loop for a six-joint URDF arm with an accelerometer on its base, on
// gravcomp::control: PD plus dynamic gravity at 1 kHz, bounded by the URDF's effort limits. The
// robot's I/O is simulated so that it runs anywhere: the base rocks 10 degrees at 0.5 Hz, the arm
// holds its pose, and one accelerometer reading is garbage. A real robot reads its sensors where
// this program makes them up, and sends output().torque (or motor_torque) to its drives.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <gravcomp/control.hpp>
#include <gravcomp/gravcomp.hpp>
#include <gravcomp/urdf.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: control_loop ARM.urdf\n";
    return 2;
  }
  try {
    const auto arm = gravcomp::loadUrdf<double, gravcomp::Dynamic>(argv[1]);
    const int n = arm.size();
    gravcomp::control::ControllerConfig config;  // PD+DG, damping on the velocity error
    config.kp = 300.0 * Eigen::MatrixXd::Identity(n, n);
    config.kd = 20.0 * Eigen::MatrixXd::Identity(n, n);
    config.target.home = Eigen::VectorXd::Zero(n);
    config.target.home.head(std::min(n, 3)) << 0.0, -1.2, 1.0;
    gravcomp::control::Controller controller(arm, config);  // may throw: everything is checked here

    gravcomp::Workspace<double, gravcomp::Dynamic> workspace(arm);  // for this program's own check
    const Eigen::VectorXd q = config.target.home, qdot = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd hold(n);
    const int ticks = 2000;
    int answered = 0;
    double worst = 0.0;
    for (int k = 0; k < ticks; ++k) {  // from here on nothing allocates, throws or locks
      const std::int64_t utime = 1000 * k;
      const double tilt = 10.0 * M_PI / 180.0 * std::sin(2.0 * M_PI * 0.5 * utime * 1e-6);
      const Eigen::Vector3d reading(0.0, 9.81 * std::sin(tilt), 9.81 * std::cos(tilt));  // specific force, m/s^2
      (void)controller.offerAccelerometer(utime, reading);
      if (k == 700) (void)controller.offerAccelerometer(utime, Eigen::Vector3d(NAN, 0.0, 9.81));  // rejected, counted
      // The state, and when it arrived on this program's own clock (here: on time).
      const gravcomp::control::TickVerdict verdict = controller.tick({utime, /*run_id=*/1, q, qdot}, utime);
      if (!gravcomp::control::commands(verdict)) continue;
      ++answered;  // a robot would send controller.output().torque now
      if (gravcomp::compensation(arm, workspace, q, Eigen::Vector3d(-reading), hold) == gravcomp::Status::Ok)
        worst = std::max(worst, (controller.output().torque - hold).cwiseAbs().maxCoeff());
    }
    const auto& out = controller.output();
    std::printf("%d joints, %d of %d states answered, rejected readings %lld\n", n, answered, ticks,
                static_cast<long long>(out.counters.non_finite_input));
    std::printf("largest difference from the exact holding torque: %.3g N m (%s)\n", worst, worst < 1e-9 ? "exact" : "NOT EXACT");
    std::printf("torque limits from the URDF:");
    for (int i = 0; i < n; ++i) std::printf(" %g", controller.config().max_torque[i]);
    std::printf("\n");
  } catch (const gravcomp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
