#pragma once
// Private to the library: urdfdom's parser with its console output captured. Used by the URDF
// loader; other layers get it through parseUrdfModel() (gravcomp/urdf_model.hpp).

#include <string>

#include <urdf_parser/urdf_parser.h>

namespace gravcomp::detail {

/// Parses a URDF document; throws gravcomp::UrdfError with urdfdom's first error on one line.
/// `source` names the document in the message.
urdf::ModelInterfaceSharedPtr parseUrdfQuietly(const std::string& xml, const std::string& source);

/// Reads a whole file with the core's readTextFile(), capped at kMaxUrdfBytes; throws
/// gravcomp::UrdfError when it is refused (missing, a directory or a pipe, a NUL byte, too large)
/// or empty.
std::string readUrdfFile(const std::string& path);


}  // namespace gravcomp::detail
