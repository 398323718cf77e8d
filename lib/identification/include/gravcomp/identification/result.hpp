#pragma once
// What an identification found: the parameters with their uncertainty, what the data could and
// could not tell apart, and what had to be held physical (docs/design.md §8).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace gravcomp::identification {

inline constexpr double kDefaultTiltThreshold = 2.0 * 3.14159265358979323846 / 180.0;  // rad

struct Settings {
  /// Estimate a constant torque (N m) or force (N) per joint besides the masses.
  bool offsets = false;
  /// A hold counts as tilted when its apparent gravity is further than this from the base's -z (rad).
  double tilt_threshold = kDefaultTiltThreshold;
  /// A direction is identified when its singular value exceeds this fraction of the largest one
  /// (in the length-scaled parameters, see Result::length_scale).
  double rank_tolerance = 1e-6;
};

/// One parameter: a link's mass (kg) or one component of its first moment m c (kg m, the link's
/// own frame), or a joint's offset (N m or N).
struct ParameterEstimate {
  std::string name;         ///< "LINK.m", "LINK.mcx", "LINK.mcy", "LINK.mcz", "JOINT.offset"
  double nominal = 0.0;
  double value = 0.0;
  double sigma = 0.0;       ///< standard deviation from the residual; NaN when the data leave no degree of freedom or do not see it at all
  double determined = 0.0;  ///< 1: fixed by the data alone; 0: held at nominal; between: part of a combination
};

/// A combination of parameters (a unit direction in the length-scaled parameters).
struct Combination {
  Eigen::VectorXd direction;  ///< over all parameters, length-scaled (mass entries are m * length_scale)
  double value = 0.0;         ///< direction . scaled parameters (kg m)
  double sigma = 0.0;         ///< kg m; NaN as in ParameterEstimate
  std::string text;           ///< its largest terms, e.g. "+0.71 l2.mcy -0.70 l3.mcx"
};

/// A link whose mass came out negative (or zero with a first moment): moved to zero mass and first
/// moment. Where the holds cannot see the change, the fit is the same (changes_fit false); where
/// they ask for it themselves, the link is held there and the rest refitted. The numbers say why;
/// gravcomp-identify's report words them.
struct PhysicalFix {
  enum class Cause { NegativeMass, FirstMomentWithoutMass };
  int link = 0;
  double unconstrained_mass = 0.0;  ///< kg, before the fix
  bool changes_fit = true;
  Cause cause = Cause::NegativeMass;  ///< NegativeMass exactly when unconstrained_mass < 0
};

struct Result {
  Eigen::VectorXd theta;   ///< 5n: (m, mcx, mcy, mcz) per link, then n offsets (zero unless estimated)
  std::vector<ParameterEstimate> parameters;  ///< the estimated ones, in theta's order
  int holds = 0, tilted_holds = 0;
  int parameter_count = 0;  ///< estimated parameters (4n, or 5n with offsets)
  int rank = 0;             ///< identified combinations, all holds
  int rank_level = 0;       ///< identified combinations from the level holds alone
  double condition = 0.0;        ///< of the length-scaled regressor over its identified directions
  double condition_level = 0.0;  ///< the same from the level holds alone (0 when there are none)
  double length_scale = 1.0;     ///< m: mass parameters are compared as m * length_scale with m c
  double residual_rms_nominal = 0.0;  ///< N m or N over all joint rows, nominal model
  double residual_rms = 0.0;          ///< the same, identified model
  double sigma_residual = 0.0;        ///< the residual's standard deviation (N m or N); NaN without dof
  std::vector<Combination> identified;      ///< every identified direction, best determined first
  std::vector<Combination> tilt_only;       ///< identified only thanks to the tilted holds
  std::vector<Combination> kept_nominal;    ///< not identified: held at nominal
  std::vector<PhysicalFix> fixes;
  bool rankDeficient() const { return rank < parameter_count; }
};

}  // namespace gravcomp::identification
