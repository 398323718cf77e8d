#include "gravcomp/describe.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gravcomp/text.hpp"

namespace gravcomp {
namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string limits(double lower, double upper) {
  if (std::isinf(lower) && std::isinf(upper)) return "none";
  return "[" + format("%.6g", lower) + ", " + format("%.6g", upper) + "]";
}

std::string axis(const Eigen::Vector3d& a) {
  const Eigen::Vector3d unit = unitAxis(a);
  return format("%.4g", unit.x()) + " " + format("%.4g", unit.y()) + " " + format("%.4g", unit.z());
}

const char* typeName(JointType type) { return type == JointType::Revolute ? "revolute" : "prismatic"; }

std::string names(const std::vector<std::string>& list, std::size_t skip_first) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(list.size(), skip_first + 12);
  for (std::size_t k = skip_first; k < shown; ++k) out += (k > skip_first ? ", " : "") + printable(list[k]);
  if (list.size() > shown) out += ", ... (" + std::to_string(list.size() - skip_first) + " in all)";
  return out;
}

}  // namespace

std::string describeChain(const ChainSpec& spec, const Chain<double, Dynamic>& chain) {
  std::string out;
  const int n = chain.size();
  out += "chain: base '" + printable(spec.base_name) + "' (frame B) -> tip '" + printable(spec.tip_name) + "', " + std::to_string(n) +
         " joints, " + std::to_string(spec.folded.size()) + " folded\n\n";
  out += "joints, base to tip (axis in the child link's frame; mass in kg: the link with what is merged into it "
         "and its folded bodies; carried: everything from this joint out)\n";
  std::vector<double> carried(static_cast<std::size_t>(n), 0.0);
  for (int i = n - 1; i >= 0; --i) carried[static_cast<std::size_t>(i)] = chain.mass(i) + (i + 1 < n ? carried[static_cast<std::size_t>(i) + 1] : 0.0);
  for (int i = 0; i < n; ++i) {
    const JointSpec& joint = spec.joints[static_cast<std::size_t>(i)];
    out += "  " + std::to_string(i + 1) + ". " + printable(joint.name) + ": " + typeName(joint.type) + ", axis " + axis(joint.axis) +
           ", limits " + limits(joint.lower, joint.upper) + (joint.type == JointType::Revolute ? " rad" : " m") +
           (std::isinf(joint.effort) ? std::string() : ", effort " + format("%.6g", joint.effort)) +
           (std::isinf(joint.velocity) ? std::string() : ", speed " + format("%.6g", joint.velocity)) +
           ", link '" + printable(joint.link_name) + "' " + format("%.6g", chain.mass(i)) + " kg, carried " +
           format("%.6g", carried[static_cast<std::size_t>(i)]) + " kg\n";
    if (joint.merged_links.size() > 1) out += "     merged (fixed joints): " + names(joint.merged_links, 1) + "\n";
  }
  const Eigen::Vector3d& tool = spec.tool_point;
  out += "tool point: " + format("%.6g", tool.x()) + " " + format("%.6g", tool.y()) + " " + format("%.6g", tool.z()) +
         " m in link '" + printable(spec.joints.back().link_name) + "'\n";

  if (!spec.folded.empty()) {
    // A folded body's mass with every folded body below it.
    std::vector<double> below(spec.folded.size(), 0.0);
    for (std::size_t f = spec.folded.size(); f-- > 0;) {
      below[f] += spec.folded[f].link.mass;
      if (spec.folded[f].parent >= 0) below[static_cast<std::size_t>(spec.folded[f].parent)] += below[f];
    }
    out += "\nfolded joints (off the chain; --folded NAME=VALUE moves them)\n";
    for (std::size_t f = 0; f < spec.folded.size(); ++f) {
      const FoldedJointSpec& joint = spec.folded[f];
      const std::string from = joint.parent >= 0 ? "folded body of '" + printable(spec.folded[static_cast<std::size_t>(joint.parent)].name) + "'"
                                                 : "link '" + printable(spec.joints[static_cast<std::size_t>(joint.chain_link)].link_name) + "'";
      out += "  " + printable(joint.name) + ": " + typeName(joint.type) + " from " + from + ", at " +
             format("%.6g", chain.foldedValue(static_cast<int>(f))) + ", limits " + limits(joint.lower, joint.upper) +
             ", body '" + printable(joint.link_name) + "' " + format("%.6g", joint.link.mass) + " kg (" + format("%.6g", below[f]) +
             " kg with what hangs from it)";
      if (joint.mimic_of >= 0)
        out += ", mimics '" + printable(spec.folded[static_cast<std::size_t>(joint.mimic_of)].name) + "' (x" + format("%.6g", joint.multiplier) +
               " + " + format("%.6g", joint.offset) + ")";
      out += "\n";
      if (joint.merged_links.size() > 1) out += "     merged (fixed joints): " + names(joint.merged_links, 1) + "\n";
    }
  }
  out += "\nwarnings: " + std::to_string(spec.warnings.size()) + "\n";
  for (const std::string& warning : spec.warnings) out += "  " + warning + "\n";
  return out;
}

}  // namespace gravcomp
