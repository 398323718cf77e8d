#pragma once
// urdfdom's own model of a URDF, read the way the loader reads it, for code that interprets the
// links and joints itself instead of taking the loader's ChainSpec (the Simbody harness builds
// its multibody from it, so that it checks the loader rather than repeats it). Target
// gravcomp::urdf. This header only names urdfdom's type: to walk the model, include urdfdom's
// <urdf_model/model.h> and link urdfdom::urdfdom_model.

#include <memory>
#include <string>

namespace urdf {
class ModelInterface;
}

namespace gravcomp {

/// Parses a URDF document with urdfdom, as specFromUrdfString() does before it chooses a chain:
/// at most kMaxUrdfBytes, XML nested no deeper than a URDF needs, urdfdom's console output
/// captured and any error it logs a failure, and a model of any length released without deep
/// recursion. Throws UrdfError (one line, naming `source`).
///
/// The model is urdfdom's, unchecked: urdfdom accepts a joint back to an ancestor and links such a
/// tree into a loop. Walk it only after specFromUrdfString() accepted the same document, or
/// guard every walk.
std::shared_ptr<const urdf::ModelInterface> parseUrdfModel(const std::string& xml, const std::string& source = "<string>");

}  // namespace gravcomp
