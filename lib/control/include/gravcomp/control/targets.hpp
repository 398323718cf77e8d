#pragma once
// Where the arm should be at each tick: hold a pose, follow a joint-space trajectory, move the
// tool point along the thesis's Cartesian test (§4.4: sinusoids along each base axis in turn,
// period 4 s, two cycles each, from home; each leg eased in and out over a quarter period so that
// the path has no velocity or acceleration step) through inverse kinematics on the library's Jacobian,
// or visit a list of poses and hold each still (for identification), approaching every pose once
// from below and once from above so that joint friction cancels to first order over the two holds.
// Every target has a velocity too, for damping on the velocity error: analytic for the joint
// paths, J+ times the tool's velocity for the Cartesian one.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/control/config_error.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp::control {

struct TargetConfig {
  enum class Kind {
    Hold,          ///< hold `home`
    JointWaypoints,
    JointSine,
    Cartesian,
    HoldSequence,  ///< visit `hold_poses` in turn and hold each still (for identification)
    Holds [[deprecated("use HoldSequence")]] = HoldSequence,
  } kind = Kind::Hold;
  Eigen::VectorXd home;                  ///< rad / m: held pose, start of every trajectory
  std::vector<Eigen::VectorXd> waypoints;  ///< JointWaypoints: rows of (t, q...), linear in between
  Eigen::VectorXd sine_amplitude;        ///< JointSine: per joint
  double period = 4.0;                   ///< s (JointSine, Cartesian)
  int cycles = 2;                        ///< Cartesian: cycles along each axis
  double amplitude = 0.078;              ///< m, Cartesian: wanted; reduced to stay inside the limits
  /// HoldSequence: the poses, visited in turn and then again from the first, each twice (from below, then
  /// from above, by `approach` per joint: default 0.05 rad or 0.01 m), each visit `move_time` s of
  /// smooth motion (half to the approach point, half from it, slowing gently to a stop) and
  /// `hold_time` s still. For static friction the last half must be slow enough that each joint
  /// stops on its friction, still moving the way it came (a RAVEN carriage: about 1.5 s).
  std::vector<Eigen::VectorXd> hold_poses;
  Eigen::VectorXd approach;
  double move_time = 1.0, hold_time = 1.5;
};

/// The Cartesian path's easing at `t_leg` s into a leg of `leg` s (`period` s too): a quintic
/// smoothstep from 0 to 1 over the first quarter period and back to 0 over the last, 1 in between
/// (so every peak of the sinusoid keeps the full amplitude); its derivative d/dt_leg (1/s) in
/// `slope` when given.
double cartesianLegEnvelope(double t_leg, double leg, double period, double* slope = nullptr) noexcept;

/// Where a HoldSequence is at some time: in the still part of a visit, which pair of visits (the
/// two of one pose in one round, counted from 0 across rounds) and which side it came from.
struct HoldPhase {
  long pair = -1;  ///< -1: not holding (moving, or another target)
  int side = 0;    ///< -1 approached from below (moving up), +1 from above; 0 when not holding
};

/// Keeps a reference to `chain`: the chain must outlive the generator. A temporary chain is
/// refused at compile time.
class TargetGenerator {
 public:
  /// May allocate; checks the Cartesian path against the joint limits and lowers the amplitude
  /// until it fits (see usedAmplitude()). Throws ConfigError on a bad configuration.
  TargetGenerator(const Chain<double, Dynamic>& chain, const TargetConfig& config);
  TargetGenerator(const Chain<double, Dynamic>&& chain, const TargetConfig& config) = delete;

  /// Desired joint positions and velocities at t seconds into the run. Allocation-free.
  void at(double t, Eigen::Ref<Eigen::VectorXd> q_desired, Eigen::Ref<Eigen::VectorXd> qdot_desired) noexcept;
  /// The hold at t seconds into the run (HoldSequence only; otherwise none). Allocation-free.
  HoldPhase holdPhase(double t) const noexcept;
  /// Starts over from home (a new run).
  void reset() noexcept { ik_q_ = config_.home; }
  const Eigen::Vector3d& toolTarget() const noexcept { return tool_target_; }
  bool ikLimited() const noexcept { return ik_limited_; }
  double usedAmplitude() const noexcept { return amplitude_; }

 private:
  Eigen::Vector3d cartesianPoint(double t, double amplitude) const noexcept;
  Eigen::Vector3d cartesianVelocity(double t, double amplitude) const noexcept;
  /// qdot = J+ xdot at `q` (damped least squares, position rows only).
  void jointVelocity(const Eigen::Vector3d& tool_velocity, const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> qdot) noexcept;
  /// Damped least-squares steps from `q` toward `point`; returns the remaining distance (m).
  double solveIk(const Eigen::Vector3d& point, Eigen::Ref<Eigen::VectorXd> q, int iterations) noexcept;
  bool pathFits(double amplitude);
  void prepareHoldSequence();
  void fitCartesianAmplitude();
  void waypointsAt(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept;
  void holdSequenceAt(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept;

  const Chain<double, Dynamic>& chain_;
  TargetConfig config_;
  Workspace<double, Dynamic> workspace_;
  Chain<double, Dynamic>::Jacobian jacobian_;
  Eigen::VectorXd ik_q_, step_;
  std::vector<Eigen::VectorXd> approach_points_;  // HoldSequence: per visit (pose, side)
  Eigen::Vector3d home_tool_ = Eigen::Vector3d::Zero(), tool_target_ = Eigen::Vector3d::Zero();
  double amplitude_ = 0.0;
  bool ik_limited_ = false;
};

}  // namespace gravcomp::control
