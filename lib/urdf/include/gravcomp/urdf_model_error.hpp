#pragma once
// A model error for simulation: a URDF whose chain links' masses and centres of mass differ from
// the nominal file's by a seeded random draw, and optionally an unknown payload at the tool point.
// A simulated robot built from the perturbed file and a controller built from the nominal one
// differ the way a real robot and its model do (the thesis's Chapter 5 arm had no calibrated
// masses).

#include <string>
#include <vector>

#include "gravcomp/urdf.hpp"

namespace gravcomp {

struct InertialPerturbation {
  unsigned seed = 1;
  double mass_spread = 0.1;   ///< each chain link's mass is scaled by U(1 - spread, 1 + spread)
  double com_offset = 0.005;  ///< m: each COM coordinate moves by U(-offset, offset), link frame
  double payload = 0.0;       ///< kg at the tool point, in the last chain link (a point mass)
};

struct PerturbedUrdf {
  std::string xml;                       ///< the nominal document with the chain links' <inertial> rewritten
  std::vector<std::string> description;  ///< one line per changed link, for printing at start
};

/// Draws the error from its seed (the same on every platform) and rewrites the chain links'
/// inertials; rigidly fixed links merged into a chain link move into it. Throws UrdfError for a
/// bad document and ModelError for a negative or non-finite spread, offset or payload, or a spread
/// of 1 or more.
PerturbedUrdf perturbInertials(const std::string& xml, const UrdfOptions& options, const InertialPerturbation& error,
                               const std::string& source);

}  // namespace gravcomp
