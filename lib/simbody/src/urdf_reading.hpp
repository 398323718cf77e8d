#pragma once
// Private to the harness: its own reading of urdfdom's model — which joints make the chain,
// which are folded and where they sit (the mimic rule), joint axes as unit vectors, and the
// nearest physical inertia. Written apart from the URDF loader's (lib/urdf) and the core's
// (unitAxis, nearestPhysicalInertia), so that the harness checks those features instead of
// sharing them. Walk a model only after the loader accepted it: urdfdom lets joints form loops.

#include <map>
#include <string>
#include <vector>

#include <Simbody.h>
#include <urdf_model/model.h>

#include "gravcomp/simbody/harness.hpp"

namespace gravcomp::simbody::detail {

/// Throws HarnessError "harness: URDF <source>: <what>" on one line.
[[noreturn]] void failOnUrdf(const std::string& source, const std::string& what);

/// Revolute, continuous or prismatic.
bool turnsOrSlides(const urdf::Joint& joint);

/// The joint's axis scaled to length 1 (components near the largest double do not overflow).
/// Throws HarnessError for a zero or non-finite axis.
SimTK::UnitVec3 jointAxis(const urdf::Joint& joint, const std::string& source);

/// The nearest physical rotational inertia to a symmetric `inertia` (kg m^2): unchanged when its
/// principal moments are non-negative and each at most the sum of the other two; otherwise the
/// negative moments raised to 0 and the largest lowered, the other two raised, by equal shares
/// until it equals their sum. Principal axes by Jacobi rotations.
SimTK::Mat33 physicalInertia(const SimTK::Mat33& inertia);

/// The chain a ChainChoice names, by the harness's own walk of urdfdom's tree.
struct HarnessChain {
  std::string base, tip;
  std::vector<std::string> path;    ///< links from the tip up to the base, both included
  std::vector<std::string> joints;  ///< the movable joints on the path, base to tip
  /// Movable joints off the path below the first chain joint, each with its position: the
  /// caller's (ChainChoice::folded), else by its mimic rule, else 0.
  std::map<std::string, double> folded;
};

/// Throws HarnessError naming `source` for links that do not exist, a tip not below the base,
/// no movable joint, and a bad ChainChoice::folded entry.
HarnessChain chooseChain(const urdf::ModelInterface& model, const ChainChoice& choice, const std::string& source);

}  // namespace gravcomp::simbody::detail
