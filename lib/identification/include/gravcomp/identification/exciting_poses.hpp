#pragma once
// Poses for identification, chosen for excitation: greedy D-optimal design. Candidates come from
// a Halton sequence over the joint ranges (10 % in from each limit; +-2.5 rad or +-0.3 m where a
// joint has none); each step adds the candidate that most increases log det of the length-scaled
// information matrix summed over a set of base tilts (level, and 15 degrees about +-x and +-y), so
// that the poses load every combination the holds can see, from different directions.

#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"

namespace gravcomp::identification {

/// `count` poses within the limits (at least 1). Deterministic. May allocate.
std::vector<Eigen::VectorXd> excitingPoses(const Chain<double, Dynamic>& chain, int count, int candidates = 256);

}  // namespace gravcomp::identification
