#include "gravcomp/identify_summary.hpp"

#include <cstdio>

#include "gravcomp/text.hpp"

namespace gravcomp {
namespace {

void appendFit(std::string& out, const IdentifyOutcome& o) {
  const identification::Result& result = o.result;
  appendf(out, "gravcomp-identify: %d holds (%d tilted), %d parameters, rank %d (level holds alone: %d)%s\n", result.holds,
          result.tilted_holds, result.parameter_count, result.rank, result.rank_level,
          result.rankDeficient() ? ": rank-deficient, the rest stays nominal" : "");
  appendf(out, "condition number %.4g (level holds alone: %s)\n", result.condition,
          result.rank_level > 0 ? (std::to_string(result.condition_level) + " over " + std::to_string(result.rank_level) + " directions").c_str() : "none");
  appendf(out, "%-24s %14s %14s %14s%s\n", "joint", "largest |tau|", "RMS nominal", "RMS identified", o.folds ? "   RMS held out" : "");
  for (std::size_t i = 0; i < o.joint_names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    appendf(out, "%-24s %14.6g %14.6g %14.6g", printable(o.joint_names[i]).c_str(), o.largest_torque[k], o.rms_before[k], o.rms_after[k]);
    if (o.folds) appendf(out, " %14.6g", o.held_out_rms[k]);
    appendf(out, "\n");
  }
  for (const auto& p : result.parameters)
    appendf(out, "  %-28s nominal %12.6g  identified %12.6g  sigma %10.3g  determined %.2f\n", printable(p.name).c_str(), p.nominal,
            p.value, p.sigma, p.determined);
  for (const auto& c : result.tilt_only) appendf(out, "identified only thanks to the tilted holds: %s\n", c.text.c_str());
  for (const auto& c : result.kept_nominal) appendf(out, "kept nominal (the holds cannot see it): %s\n", c.text.c_str());
  for (const auto& f : result.fixes) appendf(out, "physical: %s\n", physicalFixText(f, o.link_names).c_str());
}

void appendSensor(std::string& out, const IdentifyOutcome& o) {
  const bool estimated = o.mounting_estimated || o.bias_estimated;
  if (estimated && o.mounting.holds_used < o.result.holds)
    appendf(out, "the mounting was estimated from %d evenly spaced holds of %d\n", o.mounting.holds_used, o.result.holds);
  if (o.mounting_estimated) {
    appendf(out, "sensor-rpy: %.12g,%.12g,%.12g\n", o.sensor_rpy[0], o.sensor_rpy[1], o.sensor_rpy[2]);
    if (o.mounting.unobservable_rotation > 0)
      appendf(out, "warning: %d axis of the mounting is not seen by these holds (tilt the base in more directions)\n",
              o.mounting.unobservable_rotation);
  }
  if (o.bias_estimated) appendf(out, "sensor-bias: %.12g,%.12g,%.12g\n", o.sensor_bias[0], o.sensor_bias[1], o.sensor_bias[2]);
  if (estimated && !o.mounting.converged) appendf(out, "warning: the mounting estimate did not converge in %d iterations\n", o.mounting.iterations);
}

}  // namespace

std::string physicalFixText(const identification::PhysicalFix& fix, const std::vector<std::string>& link_names) {
  const std::string& link = link_names.at(static_cast<std::size_t>(fix.link));
  const bool negative = fix.cause == identification::PhysicalFix::Cause::NegativeMass;
  if (!fix.changes_fit)
    return "link '" + link + "': the smallest change from nominal gave it " + (negative ? "a negative mass" : "a first moment without mass") +
           "; moved to 0 kg with no first moment along combinations the holds cannot see (the fit is unchanged)";
  char text[260];
  std::snprintf(text, sizeof text,
                "link '%s': the holds themselves give it a mass of %.4g kg%s, which no body has; held at 0 kg with no "
                "first moment and the rest refitted",
                link.c_str(), fix.unconstrained_mass, negative ? "" : " with a first moment");
  return text;
}

std::string identifySummary(const IdentifyOutcome& outcome) {
  std::string out;
  appendFit(out, outcome);
  for (const auto& w : outcome.written.warnings) appendf(out, "warning: %s\n", w.c_str());
  if (outcome.offsets_estimated) {
    const auto n = static_cast<Eigen::Index>(outcome.joint_names.size());
    appendf(out, "offsets:");
    for (Eigen::Index i = 0; i < n; ++i) appendf(out, "%s%.9g", i ? "," : " ", outcome.result.theta[4 * n + i]);
    appendf(out, " (N m or N per joint; add them to the compensation, a URDF cannot carry them)\n");
  }
  appendSensor(out, outcome);
  return out;
}

}  // namespace gravcomp
