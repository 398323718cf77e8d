#pragma once
// URDF loading (target gravcomp::urdf, links urdfdom). The core headers do not include this.
//
// What becomes the chain:
//  * revolute and continuous joints turn, prismatic joints slide; axes are normalized;
//  * fixed joints, and everything hanging from them (tool frames, sensor links, side branches),
//    fold rigidly into the chain link they hang from (mass, COM and inertia combined);
//  * a movable joint off the root-to-tip path is folded at its zero position, with a warning in
//    ChainSpec::warnings;
//  * the root link is the base frame B; its mass does not matter;
//  * a link without <inertial> has zero mass.
// Floating and planar joints anywhere in the tree, mimic joints on the chain, unparsable or
// unphysical masses and inertias are errors.

#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"

namespace gravcomp {

/// Any failure to read or interpret a URDF; the message is one line naming the file and the problem.
class UrdfError : public ModelError {
 public:
  using ModelError::ModelError;
};

struct UrdfOptions {
  /// The link the chain ends at. Empty: the tree's only movable branch, followed past its last
  /// movable joint down a single line of fixed joints (to a tool frame, say). A tree with more
  /// than one movable branch needs a tip; the error lists the candidates.
  std::string tip;
};

/// Parses a URDF file into a ChainSpec. The tool point is the tip link's origin.
ChainSpec specFromUrdfFile(const std::string& path, const UrdfOptions& options = {});
/// The same from a URDF document in memory; `source` names it in messages.
ChainSpec specFromUrdfString(const std::string& xml, const UrdfOptions& options = {},
                             const std::string& source = "<string>");

/// Loads a chain; for a fixed N a URDF with another joint count fails with both counts named.
template <typename Scalar, int N>
Chain<Scalar, N> loadUrdf(const std::string& path, const UrdfOptions& options = {}) {
  const ChainSpec spec = specFromUrdfFile(path, options);
  if constexpr (N != Dynamic) {
    if (static_cast<int>(spec.joints.size()) != N)
      throw UrdfError("URDF '" + path + "': the chain has " + std::to_string(spec.joints.size()) +
                      " movable joints but the model is fixed at N = " + std::to_string(N));
  }
  return Chain<Scalar, N>(spec);
}

}  // namespace gravcomp
