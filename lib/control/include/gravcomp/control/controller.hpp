#pragma once
// The control law, one joint state at a time: PD in joint space plus a gravity term — none (PD),
// static gravity (PD+SG), dynamic gravity from the accelerometer (PD+DG, or DG alone), static
// gravity alone (SG), or the exact rotating-base term (PD+exact). Every term is computed every
// tick, whichever is applied (thesis §4.2), so a log shows what each would have done.
//
// A tick answers a joint state only when it could come from the arm: the right size, finite,
// within the joint limits plus a margin, slower than a bound, and stamped consistently with its
// run (RunClock). Its command is clipped to the torque limits — the URDF's effort limits unless
// given — and mapped to motor torques when a transmission is given. Readings and states are
// trusted once they pass these checks: nothing here can tell a well-formed forgery from the
// truth (LCM, for one, has no authentication).
//
// Threads: screen(), offerAccelerometer(), offerGyro() and countUndecodable() may be called from
// the thread that receives messages (one thread per sensor), so that every bad message of a burst
// is counted before a hand-off keeps only the newest; tick() and reportGap() from the control
// thread. Construction may allocate and throw ConfigError; nothing after it allocates,
// throws or locks.

#include <atomic>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/control/config_error.hpp"
#include "gravcomp/control/elastic_joints.hpp"
#include "gravcomp/control/flags.hpp"
#include "gravcomp/control/mode.hpp"
#include "gravcomp/control/payload_term.hpp"
#include "gravcomp/control/run_clock.hpp"
#include "gravcomp/control/sensor_estimators.hpp"
#include "gravcomp/control/targets.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp::control {

struct ControllerConfig {
  Mode mode = Mode::PD_DG;
  Damping damping = Damping::VelocityError;
  Eigen::MatrixXd kp, kd;  ///< joint space, n x n: N m/rad (N/m) and N m s/rad (N s/m)
  /// Per joint, N m or N: commands are clipped to it. Empty: the URDF's effort limits (a joint
  /// without one is a ConfigError: nothing unbounded is ever commanded).
  Eigen::VectorXd max_torque;
  /// T, motor positions m = T q (n x n, invertible); empty: no transmission. With it, the output
  /// carries motor torques T^-T tau too.
  Eigen::MatrixXd transmission;
  /// Per motor, clipped after the joint limits (needs the transmission); empty: none.
  Eigen::VectorXd max_motor_torque;
  /// A joint state further than this outside the joint limits is rejected: rad for revolute
  /// joints, m for prismatic ones.
  double limit_margin_rad = 0.2, limit_margin_m = 0.02;
  /// A joint state faster than this is rejected: rad/s and m/s. Empty: twice the URDF's velocity
  /// limit, or 50 rad/s and 5 m/s where it gives none.
  Eigen::VectorXd max_velocity;
  /// Which states to answer by their stamps, run ids and arrival (RunClock): how far a state may
  /// step ahead, how many consistent states (and, for a new run id, how long a silence of the
  /// current one) move the track, and the most the trajectory moves per state.
  RunClockSettings clock;
  AccelerometerConfig accel;
  GyroConfig gyro;
  TargetConfig target;
  /// Where the joints are. Motor: as the joint state says. Elastic: the state's positions are the
  /// motors' view (T^-1 m) of an arm with elastic transmissions, and the links are estimated from
  /// them (ElasticJointEstimator, with the transmission and cable_stiffness); the PD term, the
  /// gravity terms and the tool position all use the estimate.
  enum class JointEstimate { Motor, Elastic } joint_estimate = JointEstimate::Motor;
  Eigen::VectorXd cable_stiffness;  ///< per motor, N m/rad at the rotor: the stiffness the controller believes
  /// Where the gravity terms are evaluated: at the joints (measured or estimated), or at the
  /// desired ones, G(q_d, g) (the thesis's constant gravity compensation, after Tomei).
  enum class GravityAt { Measured, Desired } gravity_at = GravityAt::Measured;
  /// An unknown tool estimated online and added to the gravity terms (PayloadTerm); off by
  /// default. Needs a mode with a PD term (the residual it estimates from).
  PayloadTermConfig payload;
};

/// A joint state: stamp (microseconds on the robot's clock), the robot's run id, positions
/// (rad, m) and velocities (rad/s, m/s), any length (a wrong one is rejected).
struct JointState {
  std::int64_t utime;
  std::int64_t run_id;
  Eigen::Ref<const Eigen::VectorXd> position;
  Eigen::Ref<const Eigen::VectorXd> velocity;
};

/// What tick() did with a joint state.
/// A refusal has the name of its Rejection (and of its flag:: bit and Counters field).
enum class [[nodiscard]] TickVerdict {
  Commanded,       ///< output().torque answers this state
  Repeated,        ///< the state the last command answered, again: output() is unchanged
  SizeMismatch,    ///< wrong joint count
  NonFiniteInput,  ///< a NaN or infinity
  BeyondLimits,    ///< beyond the joint limits plus the margin, or too fast
  BadTime,         ///< older than the last state of its run
  Unconfirmed,     ///< not (yet) continuing the run the controller follows (RunClock)
  RejectedSize [[deprecated("use SizeMismatch")]] = SizeMismatch,
  RejectedNonFinite [[deprecated("use NonFiniteInput")]] = NonFiniteInput,
  RejectedLimits [[deprecated("use BeyondLimits")]] = BeyondLimits,
  RejectedTime [[deprecated("use BadTime")]] = BadTime,
};
/// True when the verdict comes with a command to send.
inline bool commands(TickVerdict verdict) noexcept { return verdict == TickVerdict::Commanded || verdict == TickVerdict::Repeated; }

/// Everything a tick computed, sized once. After a rejected state only `flags`, `counters` and
/// `state_utime` change; the terms are those of the last answered state.
struct Output {
  Eigen::VectorXd torque;          ///< N m or N: what to command, within the limits
  Eigen::VectorXd motor_torque;    ///< per motor (empty without a transmission)
  Eigen::VectorXd target, target_velocity;         ///< desired q and qdot
  Eigen::VectorXd position_error, velocity_error;  ///< desired - measured (the velocity error
                                                   ///< is -qdot under absolute damping)
  Eigen::VectorXd pd, sg, dg, exact;               ///< the terms (joint space)
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< m/s^2, apparent gravity used, base frame
  double sensor_age = -1.0;        ///< s since the last good accelerometer reading (-1: none)
  Eigen::Vector3d tool_position = Eigen::Vector3d::Zero(), tool_target = Eigen::Vector3d::Zero();  ///< m, base frame
  /// The joint positions the terms used: the state's, or the elastic estimate from them.
  Eigen::VectorXd estimated_position;
  HoldPhase hold;                  ///< the identify target's hold this state falls in (pair -1: none)
  /// The payload term (ControllerConfig::payload): the term added to sg, dg and exact, the
  /// payload applied (kg; m from the tool point, last link's axes), the latest estimate's sigma
  /// (m, c_x, c_y, c_z; -1 before any, infinity where undetermined) and the state.
  Eigen::VectorXd payload;
  double payload_mass = 0.0;
  Eigen::Vector3d payload_com = Eigen::Vector3d::Zero();
  Eigen::Vector4d payload_sigma = Eigen::Vector4d::Constant(-1.0);
  PayloadState payload_state = PayloadState::None;
  std::int64_t state_utime = 0, run_id = 0;  ///< the state this answers
  std::uint32_t flags = 0;         ///< flag:: bits of this tick
  Counters counters;               ///< rejections since start
  std::int64_t longest_gap_us = 0; ///< longest time without a joint state, since start
};

/// Keeps a reference to `chain` (callers change its payloads at run time): the chain must outlive
/// the controller. A temporary chain is refused at compile time.
class Controller {
 public:
  Controller(const Chain<double, Dynamic>& chain, const ControllerConfig& config);
  Controller(const Chain<double, Dynamic>&& chain, const ControllerConfig& config) = delete;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Any one thread: a reading in the sensor frame (m/s^2, rad/s), checked and counted here.
  ReadingVerdict offerAccelerometer(std::int64_t utime, const Eigen::Vector3d& specific_force) noexcept {
    return gravity_.offer(utime, specific_force);
  }
  ReadingVerdict offerGyro(std::int64_t utime, const Eigen::Vector3d& angular_velocity) noexcept { return gyro_.offer(utime, angular_velocity); }
  /// Any thread: a message that did not decode (counted with the wrong-size states).
  void countUndecodable() noexcept { log_.count(Rejection::SizeMismatch); }
  /// Any one receiving thread, optional: the checks that need no history (size, finite, limits),
  /// counted here. Commanded means "pass it on to tick()" (which checks again and judges the
  /// stamps); anything else: drop it, it is counted.
  TickVerdict screen(const JointState& state) noexcept;

  /// Control thread: one step for a joint state that arrived at `now_us` on the controller's own
  /// monotonic clock (microseconds, e.g. std::chrono::steady_clock; it only measures how long
  /// the current run has been silent).
  TickVerdict tick(const JointState& state, std::int64_t now_us) noexcept;
  /// Control thread: no joint state for `gap_us`; output() says so (flags, longest gap).
  void reportGap(std::int64_t gap_us) noexcept;

  const Output& output() const noexcept { return out_; }
  /// The configuration as resolved (limits filled in from the URDF).
  const ControllerConfig& config() const noexcept { return config_; }
  const Chain<double, Dynamic>& chain() const noexcept { return chain_; }
  const TargetGenerator& target() const noexcept { return target_; }
  long ticks() const noexcept { return ticks_; }
  /// Joint count of the last state rejected for its size (-1: none), for a one-time warning.
  long lastRejectedJointCount() const noexcept { return last_rejected_count_; }

 private:
  TickVerdict admit(const JointState& state, std::int64_t now_us) noexcept;
  TickVerdict checkContent(const JointState& state) noexcept;
  TickVerdict reject(Rejection why, TickVerdict verdict) noexcept;
  bool withinLimits(const JointState& state) const noexcept;
  void restart() noexcept;
  void computeTerms(const JointState& state) noexcept;
  void applyModeAndLimits() noexcept;
  bool mapToMotors() noexcept;
  void describe() noexcept;
  void finishFlags() noexcept;

  const Chain<double, Dynamic>& chain_;
  ControllerConfig config_;
  Workspace<double, Dynamic> workspace_;
  RejectionLog log_;
  GravityEstimator gravity_;
  GyroEstimator gyro_;
  TargetGenerator target_;
  RunClock clock_;
  Eigen::MatrixXd motor_from_joint_torque_, joint_from_motor_torque_;  // T^-T and T^T
  std::optional<ElasticJointEstimator> elastic_;
  std::optional<PayloadTerm> payload_;
  Eigen::VectorXd q_, qdot_, unclipped_;
  Output out_;
  std::uint32_t tick_flags_ = 0;
  bool answered_ = false;
  long ticks_ = 0;
  std::atomic<long> last_rejected_count_{-1};
};

}  // namespace gravcomp::control
