#pragma once
// The URDF options every app that reads a URDF takes: --tip LINK, --base LINK, --strict, and
// --folded NAME=VALUE,... (repeatable) for the movable joints off the chain.

#include <map>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp::cli {

/// Option names to add to parseOptions()'s `known` list, and the flag among them.
inline const std::vector<std::string> kUrdfOptionNames = {"tip", "base", "strict"};
inline const std::vector<std::string> kUrdfFlags = {"strict"};

inline UrdfOptions urdfOptions(const CommandLine& options) {
  UrdfOptions out;
  if (options.count("tip")) out.tip = options.at("tip");
  if (options.count("base")) out.base = options.at("base");
  out.strict = options.count("strict") > 0;
  return out;
}

/// "--folded a=0.3,b=-1 --folded c=2": positions by joint name (rad, m). A name given twice is an error.
inline std::map<std::string, double> foldedPositions(const CommandLine& options) {
  std::map<std::string, double> out;
  for (const std::string& text : options.all("folded")) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const std::string item = text.substr(start, comma - start);
      const std::size_t equals = item.rfind('=');
      if (equals == std::string::npos || equals == 0)
        throw UsageError("--folded: '" + printable(item) + "' is not NAME=VALUE (a joint off the chain and its position, rad or m)");
      const std::string name = item.substr(0, equals);
      if (out.count(name)) throw UsageError("--folded: joint '" + printable(name) + "' is given twice");
      out[name] = parseNumbers("folded", item.substr(equals + 1), 1)[0];
      start = comma + 1;
    }
  }
  return out;
}

/// Sets each folded position on `chain`; UsageError naming the joint when it is not a folded
/// joint of this chain, or is a mimic joint (its master sets it).
template <typename Chain>
void applyFoldedPositions(Chain& chain, const std::map<std::string, double>& positions) {
  for (const auto& [name, value] : positions) {
    const int index = chain.foldedIndex(name);
    if (index < 0) {
      std::string known;
      for (int k = 0; k < chain.foldedCount() && k < 20; ++k) known += (k ? ", " : "") + printable(chain.foldedName(k));
      if (chain.foldedCount() > 20) known += ", ...";
      throw UsageError("--folded: '" + printable(name) + "' is not a movable joint off the chain (folded joints: " +
                       (known.empty() ? std::string("none") : known) + ")");
    }
    if (chain.foldedIsMimic(index)) throw UsageError("--folded: '" + printable(name) + "' is a mimic joint; set its master instead");
    if (chain.setFoldedJoint(index, value) != Status::Ok) throw UsageError("--folded: bad value for '" + printable(name) + "'");
  }
}

}  // namespace gravcomp::cli
