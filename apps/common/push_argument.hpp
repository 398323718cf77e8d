#pragma once
// --push T,JOINT,VALUE,DURATION, as gravcomp-plant and gravcomp-experiment take it: JOINT by
// number from 1 or by name; VALUE N m or N (joint space); T and DURATION in s.

#include <string>
#include <vector>

#include "gravcomp/simbody/plant.hpp"

namespace gravcomp::cli {

/// Throws UsageError, in one line, for anything else.
simbody::JointPush parsePush(const std::string& text, const std::vector<std::string>& joint_names);

}  // namespace gravcomp::cli
