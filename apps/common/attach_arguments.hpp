#pragma once
// Tool changes, as gravcomp-plant and gravcomp-experiment take them:
//   --attach T,WHERE,KG[,X,Y,Z]  (repeatable) a payload of KG kg put on WHERE (a link's name, or
//                                 tool) at T s, its centre of mass at X,Y,Z m in WHERE's frame
//   --detach T,WHERE             (repeatable) everything on WHERE taken off at T s
//   --payload KG                 the same as --attach 0,tool,KG

#include <vector>

#include "command_line.hpp"
#include "gravcomp/simbody/plant.hpp"

namespace gravcomp::cli {

/// The attachments in the order given (--payload's first), each detach applied to what is on its
/// link then. Throws UsageError, in one line, for a malformed value, a negative time, a mass that
/// is not positive (or above 1000 kg), a centre of mass beyond 10 m, a detach with nothing on its
/// link, or more than simbody::kMaxAttachments. The plant checks the link names.
std::vector<simbody::Attachment> parseAttachments(const CommandLine& options);

}  // namespace gravcomp::cli
