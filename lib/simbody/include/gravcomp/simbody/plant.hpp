#pragma once
// SimbodyPlant: the harness's robot as a dynamic system to control — free joints driven by
// commanded torques, each motor's rotor inertia reflected through its transmission, optional
// joint friction and torque saturation, hard stops at the URDF's joint limits (a stiff spring and
// damper past each), on the same prescribed moving base.
//
// Rotor inertia: a rotor body per motor on a Pin on the base, tied to the joints by
// Simbody's CoordinateCoupler as m = T q (the transmission, cable coupling included); without it
// the RAVEN's own high gains cannot run (docs/design.md §3).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/simbody/base_motion.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace gravcomp::simbody {

struct PlantOptions : ChainChoice {
  double gravity = kStandardGravity;  ///< m/s^2 along Ground's -z
  Eigen::MatrixXd transmission;  ///< T (motors x joints): rotor angle m = T q; empty: no rotors
  Eigen::VectorXd rotor_inertia; ///< kg m^2 per motor, about its axis
  Eigen::VectorXd viscous;       ///< per joint: N m s/rad or N s/m (empty: none)
  Eigen::VectorXd coulomb;       ///< per joint: N m or N, smoothed below 1e-3 rad/s (empty: none)
  /// Per joint: |command| is clipped to it. Empty: the URDF's effort limits (no limit for a joint
  /// without one), the same limits a controller built from that URDF uses.
  Eigen::VectorXd max_torque;
  double accuracy = 1e-6;        ///< integrator accuracy (error controlled)
  /// Runge-Kutta-Merson (4th order, 5 evaluations a step), or Runge-Kutta 3 (3rd order, about
  /// twice as fast here; metrics of a closed loop agree to five digits at accuracy 1e-4).
  enum class Integrator { RungeKuttaMerson, RungeKutta3 } integrator = Integrator::RungeKuttaMerson;
};

/// A rectangular external generalized force on one joint (a push by hand): `value` N m or N from
/// `start` s for `duration` s of simulated time.
struct JointPush {
  double start = 0.0, duration = 0.0;
  int joint = 0;  ///< index, from 0
  double value = 0.0;
};

/// The external torque of the pushes active at t (start <= t < start + duration), summed, into
/// `torque` (sized to the joint count; pushes on other joints are ignored). Allocation-free.
void pushTorque(const std::vector<JointPush>& pushes, double t, Eigen::Ref<Eigen::VectorXd> torque) noexcept;

class SimbodyPlant {
 public:
  /// Throws HarnessError for a bad URDF or a bad option (sizes, negative inertia or friction).
  SimbodyPlant(const std::string& urdf_path, const BaseTrajectory& motion, const PlantOptions& options = {});
  SimbodyPlant(const UrdfDocument& urdf, const BaseTrajectory& motion, const PlantOptions& options = {});
  ~SimbodyPlant();

  int jointCount() const;
  const std::vector<std::string>& jointNames() const;

  /// Sets time, joint positions and velocities (rotors follow through T).
  void reset(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  /// Applies `command` (joint space, N m or N; clipped to max_torque) for dt seconds. Throws
  /// HarnessError, in one line, when Simbody's integrator fails.
  void step(const Eigen::VectorXd& command, double dt);
  /// Brakes, as a real arm's: engaged, every joint is locked where it is (velocity zero) and
  /// commands have no effect until they are released.
  void setBrakes(bool engaged);
  bool brakesEngaged() const;
  /// An external generalized force on each joint (N m or N, joint space: a push by hand, a
  /// collision), added to the actuators' torque after saturation, until changed. Throws
  /// HarnessError for a wrong size or a non-finite value.
  void setExternalTorque(const Eigen::VectorXd& torque);
  const Eigen::VectorXd& externalTorque() const;
  /// The torque limits in force (max_torque, or the URDF's).
  const Eigen::VectorXd& torqueLimits() const;

  double time() const;
  const Eigen::VectorXd& positions() const;
  const Eigen::VectorXd& velocities() const;
  const Eigen::VectorXd& appliedTorque() const;  ///< the command after saturation

  SensorReading sensor(const SensorMount& mount) const;  ///< at the current time
  BaseState base() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gravcomp::simbody
