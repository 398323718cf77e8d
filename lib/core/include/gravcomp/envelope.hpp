#pragma once
// The worst-case holding torque of each joint (or motor) on a moving base, for sizing actuators
// (docs/design.md §11). Static holding only: the base's rotation rates and the arm's own motion
// are left out.
//
// The compensation is linear in the apparent gravity g_B: joint i's torque is a_i(q) . g_B, with
// a_i(q) = (G_i(q, e_x), G_i(q, e_y), G_i(q, e_z)). The bounds below describe the set of g_B
// exactly, so the worst case over it has a closed form for each configuration; only the
// configuration is searched: a dense batch sweep over the joint ranges, then local refinement.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp {

/// What the base may do, in the world frame (z up): tilt by up to tilt_max about any horizontal
/// axis, accelerate vertically within [vertical_min, vertical_max] (up positive) and horizontally
/// by up to horizontal_max in any direction, all at once.
struct BaseMotionLimits {
  double tilt_max = 0.0;        ///< rad, 0 .. pi/2
  double vertical_min = 0.0;    ///< m/s^2
  double vertical_max = 0.0;    ///< m/s^2
  double horizontal_max = 0.0;  ///< m/s^2, >= 0
  double gravity_magnitude = kStandardGravity;  ///< g0, m/s^2, > 0 (a magnitude: level gravity is (0, 0, -g0))
};
using BaseMotionBounds [[deprecated("use BaseMotionLimits")]] = BaseMotionLimits;

/// Empty when the bounds are usable; otherwise one line saying what is wrong (a NaN or infinity, a
/// negative magnitude, a tilt beyond 90 degrees, min above max). A vertical acceleration down to
/// free fall and beyond is allowed: the apparent gravity then vanishes or points up.
std::string checkBounds(const BaseMotionLimits& bounds);

/// The largest value of a . g_B over the bounds' set of apparent gravities, and where it is.
struct WorstBaseState {
  double value = 0.0;
  Eigen::Vector3d g_B = Eigen::Vector3d::Zero();                        ///< the apparent gravity in B attaining it (m/s^2)
  double tilt = 0.0;                                                    ///< rad
  Eigen::Vector3d tilt_axis_B = Eigen::Vector3d::UnitX();               ///< unit, horizontal: the base turned about it, in B
  double vertical = 0.0;                                                ///< m/s^2, up positive
  Eigen::Vector3d horizontal_acceleration_B = Eigen::Vector3d::Zero();  ///< the base's horizontal acceleration, in B (m/s^2)
};
/// Closed form (see the header comment); the bounds must pass checkBounds().
WorstBaseState maximizeOverBaseMotion(const Eigen::Vector3d& a, const BaseMotionLimits& bounds) noexcept;
/// Only the value: max over the set of |a . g_B|.
double worstMagnitude(const Eigen::Vector3d& a, const BaseMotionLimits& bounds) noexcept;

struct EnvelopeOptions {
  int grid = 16;                ///< sweep points per joint, endpoints included (>= 2)
  long max_sweep = 1L << 17;    ///< beyond grid^n configurations, this many Halton points instead
  int refine_starts = 8;        ///< the best sweep points of each output refined locally
  int payload_link = -1;        ///< a point payload of 0 .. payload_mass_max (kg) on this link (none there yet)
  double payload_mass_max = 0.0;
  Eigen::Vector3d payload_com = Eigen::Vector3d::Zero();  ///< where, in the link's own frame (m)
  /// Optional motor outputs: motor torques = motor_map * joint torques (a transmission's T^-T).
  Eigen::MatrixXd motor_map;
  int curve_points = 11;        ///< the worst cases at tilt limits 0 .. tilt_max, evenly spaced
};

/// One output (a joint's torque or force, or a motor's torque).
struct OutputWorstCase {
  double worst = 0.0;        ///< the largest |compensation| found (N m or N)
  double signed_value = 0.0; ///< the compensation there (its sign: the direction the actuator pushes)
  Eigen::VectorXd q;         ///< the configuration (rad, m)
  WorstBaseState state;      ///< the base state (state.g_B reproduces signed_value at q)
  double payload_mass = 0.0; ///< kg at the worst case
  double level = 0.0;        ///< the largest |compensation| with the base level and still, over the range
  Eigen::VectorXd level_q;
  std::vector<double> curve;  ///< worst case at each of EnvelopeOptions::curve_points tilt limits
};

struct Envelope {
  std::vector<OutputWorstCase> joints, motors;
  long swept = 0;           ///< configurations in the sweep
  bool full_grid = false;   ///< the sweep was the grid itself (else Halton points)
  long refine_evaluations = 0;
  std::vector<double> curve_tilts;  ///< rad
};

/// Searches the joint ranges (continuous joints: one turn) of `chain`. Throws ArgumentError
/// (types.hpp) with one line for bad bounds or options (a prismatic joint without limits, a
/// payload link out of range, a motor map of the wrong size) or a chain whose compensation is not
/// finite in its range.
Envelope actuatorEnvelope(const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds, const EnvelopeOptions& options = {});

}  // namespace gravcomp
