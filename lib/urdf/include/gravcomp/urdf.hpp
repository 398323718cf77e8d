#pragma once
// URDF loading (target gravcomp::urdf, links urdfdom). The core headers do not include this.
//
// What becomes the chain (the README's "Your robot's URDF" says the same for users):
//  * the base link (UrdfOptions::base, default the root) is the frame B; links fixed to it, and
//    everything above or beside it, belong to the base and are not read at all;
//  * revolute and continuous joints turn, prismatic joints slide; axes are normalized;
//  * fixed joints, and everything rigid hanging from them (tool frames, sensor links, side
//    branches), fold into the chain link they hang from (mass, COM and inertia combined);
//  * a movable joint off the base-to-tip path becomes a folded joint (ChainSpec::folded): the
//    rigid body below it hangs from its chain link at position 0, movable at run time with
//    Chain::setFoldedJoint(); a mimic joint among them follows its master;
//  * floating and planar joints are errors on the path; off it they are held rigid at their
//    origin, with a warning;
//  * a link without <inertial> has zero mass; rotational inertia does not change G(q, g), so an
//    unphysical one becomes a warning and the nearest physical inertia (nearestPhysicalInertia)
//    for exactCompensation() and the Simbody harness. Negative or non-finite masses and
//    non-finite numbers are errors. UrdfOptions::strict restores refusal of unphysical inertias
//    and of floating or planar joints anywhere, checks every link of the file, and refuses what
//    it refused before.
// Reading is bounded: loops of joints are refused before any walk, every walk is iterative,
// and a file is read up to kMaxUrdfBytes.

#include <cstddef>
#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"
#include "gravcomp/text.hpp"

namespace gravcomp {

/// Any failure to read or interpret a URDF; the message is one line naming the file and the problem.
class UrdfError : public ModelError {
 public:
  using ModelError::ModelError;
};

/// The largest URDF file read, in bytes actually read (a device such as /dev/zero reports size 0):
/// 256 MiB, room for some 300 000 verbosely written links.
inline constexpr std::size_t kMaxUrdfBytes = std::size_t(256) << 20;

struct UrdfOptions {
  /// The link the chain ends at. Empty: the only movable branch below the base, followed past
  /// its last movable joint down a single line of fixed joints (to a tool frame, say). A tree with
  /// more than one movable branch needs a tip; the error lists the candidates.
  std::string tip;
  /// The link the chain starts at: its frame is B, where the accelerometer's mounting is given
  /// (a mobile manipulator's torso, a humanoid's chest). Empty: the root link.
  std::string base;
  /// Refuse unphysical inertias, and floating or planar joints anywhere, in every link of the file.
  bool strict = false;
};

/// The text of a URDF file, read as the loader reads one: through readTextFile() (text.hpp), at
/// most kMaxUrdfBytes and no NUL byte (a device such as /dev/zero is refused, not read forever),
/// a directory, a pipe, an unreadable or an empty file refused. Throws UrdfError naming the file.
std::string readUrdfText(const std::string& path);

/// Parses a URDF file into a ChainSpec. The tool point is the tip link's origin.
ChainSpec specFromUrdfFile(const std::string& path, const UrdfOptions& options = {});
/// The same from a URDF document in memory; `source` names it in messages.
ChainSpec specFromUrdfString(const std::string& xml, const UrdfOptions& options = {},
                             const std::string& source = "<string>");

// printable(text): the core's (gravcomp/text.hpp), included here for the callers that have
// always found it in this header. URDF names in a message or a report stay on one line; the
// loader's errors and warnings are already written this way.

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
