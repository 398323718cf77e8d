#pragma once
// Prescribed motions of the arm's base, composable, each from a one-line text spec.
//
// The base frame B starts coincident with Ground (z up, gravity -z). Its motion is a translation
// of a carrier frame C (axes parallel to Ground) followed by rotation stages, each a turn about a
// fixed axis through a fixed pivot, all given in C at zero angles; stages apply ground-side first.
//
// Spec syntax: "name key=value key=value", separators spaces or commas, vectors as [x,y,z],
// axes also as x, y or z; angles in degrees, frequencies in Hz, lengths in m, times in s.
//   still
//   accel      a=[ax,ay,az]                              constant acceleration (m/s^2)
//   vehicle    axis=x accel=3 accel_time=4 cruise=3 brake=6   speed up, cruise, brake to rest
//   elevator   accel=1.5 accel_time=2 cruise=4              up: speed up, cruise, slow to rest
//   heave      amp=[0.5] freq=[0.2]                         vertical sum of sinusoids
//   parabolic  high=1.8 low=0 pull=20 float=20              specific force 1 g -> high -> low -> high -> 1 g
//   tilt       axis=x deg=20 pivot=[0,0,0]                   a fixed tilt
//   rock       axis=x min=10 max=20 freq=1 pivot=[0,0,0]     angle = mid + half-range * sin(2 pi f t)
//   turn       rate=0.3 radius=5                             yaw at a constant rate about a vertical
//                                                            axis through [0, radius, 0]
//   tilt-steps roll=[0,15,-15,0,0,10] pitch=[0,0,0,15,-15,-20] hold=20 move=2
//                                                            held tilts about x, then y, in turn; smooth
//                                                            moves of `move` s between them
//   ship       roll=[5] roll_freq=[0.1] pitch=[2] pitch_freq=[0.15] heave=[1] heave_freq=[0.08]

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/simbody/signal.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp::simbody {

/// An unknown motion, an unknown or malformed parameter, or a non-physical value.
class MotionError : public gravcomp::Error {
 public:
  using gravcomp::Error::Error;
};

struct RotationStage {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, in the carrier frame at zero angles
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< m, a point on the axis, carrier frame
  Signal angle;                                     ///< rad
};

/// The base's prescribed trajectory over time: a translation, then rotation stages.
struct BaseTrajectory {
  std::array<Signal, 3> translation;  ///< carrier origin in Ground, m
  std::vector<RotationStage> rotations;
  std::string description;            ///< the specs it was made from

  /// True when some stage's angle is not identically zero (a tilt, or turning).
  bool rotates() const;
  /// True when some stage's angle changes with time: the base has an angular rate or
  /// acceleration at some time, so DG alone is not exact.
  bool turns() const;
  BaseTrajectory& operator+=(const BaseTrajectory& other);
};
using BaseMotion [[deprecated("use BaseTrajectory")]] = BaseTrajectory;

/// One motion from a spec line (see the header comment). Throws MotionError.
BaseTrajectory parseMotion(const std::string& spec);
/// Several specs combined (translations add, rotation stages chain).
BaseTrajectory parseMotions(const std::vector<std::string>& specs);
/// A scenario file: one spec per line; blank lines and lines starting with # are skipped. Read
/// with readTextFile() (text.hpp): at most 16 MiB, no NUL byte. Throws MotionError naming the file.
BaseTrajectory loadScenario(const std::string& path);
/// The names parseMotion() knows.
std::vector<std::string> motionNames();

}  // namespace gravcomp::simbody
