#pragma once
// SimbodyPlant: the harness's robot as a dynamic system to control — free joints driven by
// commanded torques, each motor's rotor inertia reflected through its transmission, optional
// joint friction and torque saturation, hard stops at the URDF's joint limits (a stiff spring and
// damper past each), on the same prescribed moving base.
//
// Rotor inertia: a rotor body per motor on a Pin on the base, tied to the joints by
// Simbody's CoordinateCoupler as m = T q (the transmission, cable coupling included); without it
// the RAVEN's own high gains cannot run (docs/design.md §3).
//
// Elastic cables (CableModel::Elastic, docs/design.md §13): the rotors are tied to the joints by
// a spring and damper per motor instead, the command drives the rotors (tau_m = T^-T tau), a
// rotor can stick (held by a mobilizer lock until the torque on it exceeds its stiction), and
// the joints are sensed as the RAVEN software senses them, through the motor encoders.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/simbody/base_motion.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace gravcomp::simbody {

/// The tool's cables on a RAVEN's insertion carriage: the tool motors turn as the carriage moves,
/// so their rotors' inertia moves with that one joint, and the cables drag on it.
/// They add rotor_inertia * ratio^2 to that joint (a rotor on the base, coupled rigidly).
struct ToolCables {
  int joint = -1;              ///< the joint they drag (from 0); -1: none
  double rotor_inertia = 0.0;  ///< kg m^2: the tool motors' rotors together
  double ratio = 0.0;          ///< rad of those rotors per m (or rad) of the joint
  double coulomb = 0.0;        ///< N (or N m) on the joint: the cables' friction, smoothed below 1e-3 m/s
  double viscous = 0.0;        ///< N s/m (or N m s/rad) on the joint
};

/// A payload a tool change puts on the arm: real mass in the multibody, welded to a link from
/// attach_time until detach_time (each on the step that starts at or after it).
struct Attachment {
  double attach_time = 0.0;                                   ///< s
  double detach_time = std::numeric_limits<double>::infinity();  ///< s
  std::string where = "tool";                                 ///< a link's name, or "tool" (the chain's tip link)
  double mass = 0.0;                                          ///< kg, positive
  Eigen::Vector3d com = Eigen::Vector3d::Zero();              ///< m, the payload's centre of mass in that link's frame
};

/// The most attachments a plant takes (the truth channel's arrays hold this many).
inline constexpr int kMaxAttachments = 8;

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

  /// Rigid: the rotors follow m = T q exactly. Elastic: cables between them (needs a square,
  /// invertible transmission and the per-motor values below).
  enum class CableModel { Rigid, Elastic } cable_model = CableModel::Rigid;
  Eigen::VectorXd cable_stiffness;  ///< elastic, per motor: N m/rad at the rotor, on m - T q
  Eigen::VectorXd cable_damping;    ///< elastic, per motor: N m s/rad at the rotor, on the rate of m - T q
  /// Elastic, per motor: N m at the rotor. A rotor at rest is held (locked) while the torque that
  /// holds it stays at or below this, then slides against `rotor_coulomb`. Empty: never sticks.
  Eigen::VectorXd stiction;
  Eigen::VectorXd rotor_coulomb;    ///< elastic, per motor: N m at the rotor while it slides (empty: none)
  /// Encoder counts per motor turn: the sensed joint positions are T^-1 of the counted rotor
  /// angles (the true ones without rotors). 0: exact.
  int encoder_counts = 0;
  ToolCables tool_cables;
  /// Tool changes: each a point mass (with a token inertia) on its own free body, locked out of
  /// the way until attached, then welded to its link (docs/design.md §14). At most kMaxAttachments.
  std::vector<Attachment> attachments;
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
  /// The links' true joint positions and velocities (Simbody's state).
  const Eigen::VectorXd& positions() const;
  const Eigen::VectorXd& velocities() const;
  /// What a joint state reports, as the RAVEN software computes it: T^-1 of the rotor angles
  /// counted by the encoders, and T^-1 of the rotors' velocities. Without rotors, or rigid with
  /// exact encoders, the true values.
  const Eigen::VectorXd& sensedPositions() const;
  const Eigen::VectorXd& sensedVelocities() const;
  /// The rotor angles m (rad, one per motor; empty without rotors) and whether each is stuck.
  const Eigen::VectorXd& rotorPositions() const;
  bool rotorStuck(int motor) const;
  PlantOptions::CableModel cableModel() const;
  /// The options' attachments, and whether each is on the arm now.
  const std::vector<Attachment>& attachments() const;
  bool attached(std::size_t k) const;
  /// The chain joint whose link carries attachment k (its own link, or one fixed below it), from 0.
  int attachmentJoint(std::size_t k) const;
  /// What the attached payloads add to the torque that holds the arm still relative to the base
  /// (SimbodyArm::holdTorque() knows only the URDF's links): per joint, N m or N, now.
  Eigen::VectorXd attachedHoldTorque() const;
  const Eigen::VectorXd& appliedTorque() const;  ///< the command after saturation

  SensorReading sensor(const SensorMount& mount) const;  ///< at the current time
  BaseState base() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gravcomp::simbody
