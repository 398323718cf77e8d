#include "push_argument.hpp"

#include "command_line.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp::cli {

simbody::JointPush parsePush(const std::string& text, const std::vector<std::string>& joints) {
  const std::vector<std::string> parts = commaFields(text);
  if (parts.size() != 4) throw UsageError("--push takes T,JOINT,VALUE,DURATION (s, joint number from 1 or name, N m or N, s), got '" + printable(text) + "'");
  simbody::JointPush push;
  push.start = parseNumbers("push", parts[0], 1)[0];
  push.value = parseNumbers("push", parts[2], 1)[0];
  push.duration = parseNumbers("push", parts[3], 1)[0];
  if (push.start < 0 || !(push.duration > 0)) throw UsageError("--push: T must not be negative and DURATION must be positive, got '" + printable(text) + "'");
  push.joint = -1;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j] == parts[1]) push.joint = static_cast<int>(j);
  if (push.joint < 0) {
    const std::string& w = parts[1];
    const bool digits = !w.empty() && w.size() < 4 && w.find_first_not_of("0123456789") == std::string::npos;
    const int number = digits ? std::stoi(w) : 0;
    if (number < 1 || number > static_cast<int>(joints.size())) {
      std::string names;
      for (const std::string& j : joints) names += (names.empty() ? "" : ", ") + printable(j);
      throw UsageError("--push: no joint '" + printable(w) + "' (a number from 1 to " + std::to_string(joints.size()) + ", or one of " + names + ")");
    }
    push.joint = number - 1;
  }
  return push;
}

}  // namespace gravcomp::cli
