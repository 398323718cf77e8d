#include "gravcomp/urdf_model_error.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "gravcomp/urdf_inertials.hpp"

namespace gravcomp {
namespace {

// A uniform draw in [-1, 1] from a 64-bit linear congruential generator (Knuth's MMIX constants):
// the standard library's distributions differ between implementations, this does not.
class UnitDraw {
 public:
  explicit UnitDraw(unsigned seed) : state_(0x9E3779B97F4A7C15ull ^ seed) {}
  double operator()() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state_ >> 11) / static_cast<double>(1ull << 52) - 1.0;
  }

 private:
  std::uint64_t state_;
};

void check(double value, const char* what, double below) {
  if (!std::isfinite(value) || value < 0 || value >= below)
    throw ModelError(std::string("model error: the ") + what + " must be finite, non-negative" +
                     (std::isinf(below) ? std::string() : " and below " + std::to_string(below)));
}
}  // namespace

PerturbedUrdf perturbInertials(const std::string& xml, const UrdfOptions& options, const InertialPerturbation& error, const std::string& source) {
  check(error.mass_spread, "mass spread", 1.0);
  check(error.com_offset, "COM offset", INFINITY);
  check(error.payload, "payload", INFINITY);
  const ChainSpec spec = specFromUrdfString(xml, options, source);
  UnitDraw draw(error.seed);
  PerturbedUrdf out;
  std::vector<LinkInertial> links;
  std::vector<std::string> cleared;
  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    const JointSpec& joint = spec.joints[j];
    const double factor = 1.0 + error.mass_spread * draw();
    const Eigen::Vector3d shift(error.com_offset * draw(), error.com_offset * draw(), error.com_offset * draw());
    LinkInertial l;
    l.link = joint.link_name;
    l.mass = joint.link.mass * factor;
    l.com = joint.link.com + shift;
    l.inertia = joint.link.inertia * factor;
    char line[256];
    std::snprintf(line, sizeof line, "link %s: mass x%.4f (%.4f kg), COM moved by [%+.4f, %+.4f, %+.4f] m", printable(l.link).c_str(), factor,
                  l.mass, shift.x(), shift.y(), shift.z());
    out.description.push_back(line);
    if (j + 1 == spec.joints.size() && error.payload > 0) {
      // A point mass at the tool point: the link's mass properties combined with it.
      const double total = l.mass + error.payload;
      const Eigen::Vector3d com = (l.mass * l.com + error.payload * spec.tool_point) / total;
      const auto parallel = [](double m, const Eigen::Vector3d& d) { return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()); };
      l.inertia = l.inertia + parallel(l.mass, l.com - com) + parallel(error.payload, spec.tool_point - com);
      l.com = com;
      l.mass = total;
      std::snprintf(line, sizeof line, "link %s: a payload of %.4f kg nobody modelled at the tool point", printable(l.link).c_str(), error.payload);
      out.description.push_back(line);
    }
    links.push_back(l);
    for (const std::string& merged : joint.merged_links)
      if (merged != joint.link_name) cleared.push_back(merged);
  }
  out.xml = rewriteInertials(xml, links, cleared, source);
  return out;
}

}  // namespace gravcomp
