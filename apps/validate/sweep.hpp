#pragma once
// The comparisons gravcomp-validate prints: SG, DG and the exact term against Simbody's hold torque.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace gravcomp::validation {

/// Largest errors over a sweep, absolute (N m or N) and as a share of the largest hold torque.
struct Errors {
  double sg = 0, dg = 0, exact = 0;           ///< max_i |tau_i - truth_i|
  double sg_share = 0, dg_share = 0, exact_share = 0;  ///< the same over max(1, max_i |truth_i|), worst case
  double hold = 0;                            ///< largest |truth_i| seen
  void add(const Errors& other);
};

struct Sweep {
  std::vector<Eigen::VectorXd> poses;  ///< joint positions
  std::vector<double> times;           ///< s
  simbody::SensorMount sensor;             ///< where the accelerometer and gyro sit on the base
  double level_gravity = kStandardGravity;         ///< SG's assumed magnitude
};

/// Seeded random poses inside the chain's limits (where a limit is infinite: +-pi rad, +-0.5 m).
std::vector<Eigen::VectorXd> randomPoses(const Chain<double, Dynamic>& chain, int count, unsigned seed);

/// Compares the three terms with Simbody over every pose and time of the sweep.
Errors compare(const Chain<double, Dynamic>& chain, simbody::SimbodyArm& truth, const Sweep& sweep);

}  // namespace gravcomp::validation
