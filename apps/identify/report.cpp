#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gravcomp/identify_summary.hpp"
#include "gravcomp/urdf.hpp"
#include "python_plot.hpp"

extern char** environ;

namespace gravcomp::identify {
namespace {

std::string fmt(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string json(double v) { return std::isfinite(v) ? fmt(v, "%.17g") : "null"; }

std::string withoutExtension(const std::string& path) { return std::filesystem::path(path).replace_extension().string(); }

std::string baseName(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Two panels: residual RMS per joint before and after (and held out), and each parameter's
// change from nominal with its sigma.
const char* kPlotScript = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = json.load(open(sys.argv[1]))
fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
j = d["joints"]; x = range(len(j)); w = 0.27
ax[0].bar([i - w for i in x], d["rms_before"], w, label="nominal model")
ax[0].bar([i for i in x], d["rms_after"], w, label="identified")
if d["held_out_rms"]:
    ax[0].bar([i + w for i in x], d["held_out_rms"], w, label="identified, held-out holds")
ax[0].set_xticks(list(x)); ax[0].set_xticklabels(j, rotation=20)
ax[0].set_ylabel("residual RMS (N m or N)"); ax[0].set_yscale("symlog", linthresh=1e-6)
ax[0].set_ylim(0, 3 * max([1e-6] + d["rms_before"] + d["rms_after"] + d["held_out_rms"])); ax[0].legend()
ax[0].set_title("hold torque residuals per joint")
p = d["parameters"]; xs = range(len(p))
ax[1].errorbar(list(xs), [q["value"] - q["nominal"] for q in p],
               yerr=[q["sigma"] if q["sigma"] is not None else 0 for q in p], fmt="o", capsize=3)
ax[1].axhline(0, color="gray", lw=0.8)
ax[1].set_xticks(list(xs)); ax[1].set_xticklabels([q["name"] for q in p], rotation=75, fontsize=7)
ax[1].set_ylabel("identified - nominal (kg, kg m, N m)"); ax[1].set_title("parameters, +- 1 sigma")
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=110)
)PY";

bool runPlot(const std::string& json_path, const std::string& png_path) {
  return cli::runPythonScript(kPlotScript, {json_path, png_path});
}

std::string jointTable(const ReportData& d) {
  std::ostringstream t;
  t << "| joint | largest hold torque | RMS, nominal | RMS, identified |" << (d.held_out_rms.size() ? " RMS, held out |" : "") << "\n";
  t << "|---|---|---|---|" << (d.held_out_rms.size() ? "---|" : "") << "\n";
  for (std::size_t i = 0; i < d.joint_names.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    t << "| " << printable(d.joint_names[i]) << " | " << fmt(d.largest_torque[k]) << " | " << fmt(d.rms_before[k]) << " | "
      << fmt(d.rms_after[k]) << " |";
    if (d.held_out_rms.size()) t << " " << fmt(d.held_out_rms[k]) << " |";
    t << "\n";
  }
  return t.str();
}

// The numbers, for the plot and for scripts.
void writeJson(const std::string& json_path, const ReportData& d) {
  const identification::Result& r = d.result;
  std::ofstream js(json_path);
  js << "{\"joints\": [";
  for (std::size_t i = 0; i < d.joint_names.size(); ++i) js << (i ? ", " : "") << jsonString(d.joint_names[i]);
  const auto vec = [&](const Eigen::VectorXd& v) {
    std::string s = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json(v[i]);
    return s + "]";
  };
  js << "], \"rms_before\": " << vec(d.rms_before) << ", \"rms_after\": " << vec(d.rms_after) << ", \"held_out_rms\": " << vec(d.held_out_rms)
     << ", \"rank\": " << r.rank << ", \"rank_level\": " << r.rank_level << ", \"parameter_count\": " << r.parameter_count
     << ", \"condition\": " << json(r.condition) << ", \"condition_level\": " << json(r.condition_level) << ", \"parameters\": [";
  for (std::size_t k = 0; k < r.parameters.size(); ++k) {
    const auto& p = r.parameters[k];
    js << (k ? ", " : "") << "{\"name\": " << jsonString(p.name) << ", \"nominal\": " << json(p.nominal) << ", \"value\": " << json(p.value)
       << ", \"sigma\": " << json(p.sigma) << ", \"determined\": " << json(p.determined) << "}";
  }
  js << "]}\n";
  js.close();
  if (!js) throw std::runtime_error("cannot write '" + json_path + "'");
}

void summarySection(std::ostream& md, const ReportData& d) {
  const identification::Result& r = d.result;
  md << "# Identification report\n\n";
  md << "Nominal model `" << printable(d.urdf) << "`; identified model `" << printable(d.out_urdf) << "`; holds from";
  for (const std::string& f : d.holds_files) md << " `" << printable(f) << "`";
  md << ".\n\n";
  md << "- **Holds:** " << r.holds << ", of which " << r.tilted_holds
     << " tilted (apparent gravity more than 2 degrees from the base's -z).\n";
  md << "- **Parameters:** " << r.parameter_count << " (mass and first moment m·c of each link"
     << (r.parameter_count > 4 * static_cast<int>(d.joint_names.size()) ? ", and a constant offset per joint" : "") << ").\n";
  md << "- **Rank:** " << r.rank << " of " << r.parameter_count << (r.rankDeficient() ? " (rank-deficient: the rest stayed nominal, see below)" : "")
     << "; from the level holds alone " << r.rank_level << ".\n";
  md << "- **Condition number** of the length-scaled regressor (masses as m·" << fmt(r.length_scale, "%.3g")
     << " m) over its identified directions: " << fmt(r.condition) << " with every hold; "
     << (r.rank_level > 0 ? fmt(r.condition_level) + " over " + std::to_string(r.rank_level) + " directions from the level holds alone"
                          : std::string("no level holds"))
     << ".\n";
  md << "- **Residual RMS**, all joints: " << fmt(r.residual_rms_nominal) << " nominal, " << fmt(r.residual_rms)
     << " identified (N m or N); residual standard deviation " << fmt(r.sigma_residual) << ".\n\n";
}

void holdsSection(std::ostream& md, const ReportData& d, bool plotted, const std::string& json_path, const std::string& png_path) {
  md << "## Hold torques per joint\n\n" << jointTable(d) << "\n";
  if (d.folds > 0)
    md << "Held out: each hold predicted by a model identified without it (" << d.folds << "-fold cross-validation); worst error "
       << fmt(d.held_out_worst) << ".\n\n";
  else
    md << "Too few holds for a held-out prediction (at least 10 are needed).\n\n";
  if (plotted) md << "![residuals and parameters](" << baseName(png_path) << ")\n\n";
  else md << "(No figure: python3 with matplotlib did not run here. The numbers are in `" << baseName(json_path) << "`.)\n\n";
}

void parametersSection(std::ostream& md, const ReportData& d) {
  const identification::Result& r = d.result;
  md << "## Parameters\n\nFirst moments are in each link's own (URDF) frame. *Determined* is the share of the parameter the "
        "holds fix (1: by the data alone; 0: held at nominal).\n\n";
  md << "| parameter | nominal | identified | sigma | determined |\n|---|---|---|---|---|\n";
  for (const auto& p : r.parameters)
    md << "| " << printable(p.name) << " | " << fmt(p.nominal) << " | " << fmt(p.value) << " | " << fmt(p.sigma) << " | "
       << fmt(p.determined, "%.2f") << " |\n";
}

void combinationsSection(std::ostream& md, const ReportData& d) {
  const identification::Result& r = d.result;
  md << "\n## Identified combinations\n\nEach a unit direction in the length-scaled parameters (masses as m·"
     << fmt(r.length_scale, "%.3g") << " m), its value and standard deviation in kg m, best determined first.\n\n";
  for (const auto& c : r.identified) md << "- " << c.text << " = " << fmt(c.value) << " ± " << fmt(c.sigma) << "\n";
  md << "\n## Combinations identified only thanks to the tilted holds\n\n";
  if (r.tilt_only.empty()) md << (r.tilted_holds ? "None: the level holds already fix every combination the tilted ones do.\n" : "No tilted holds.\n");
  for (const auto& c : r.tilt_only) md << "- " << c.text << " = " << fmt(c.value) << " ± " << fmt(c.sigma) << " kg m\n";
  md << "\n## Combinations the holds cannot see (held at nominal)\n\n";
  if (r.kept_nominal.empty()) md << "None.\n";
  for (const auto& c : r.kept_nominal) md << "- " << c.text << "\n";
  if (!r.kept_nominal.empty())
    md << "\nThese change no hold's torque: any value of them predicts the holds equally well, so the smallest change from the "
          "nominal model is kept.\n";
  md << "\n## Physical masses\n\n";
  if (r.fixes.empty()) md << "Every identified mass is zero or positive without help.\n";
  for (const auto& f : r.fixes) md << "- " << printable(physicalFixText(f, d.link_names)) << "\n";
}

void sideBranchesSection(std::ostream& md, const ReportData& d) {
  md << "\n## Side branches\n\n";
  if (d.cleared_links.empty()) md << "No link is rigidly fixed to a chain link.\n";
  else {
    md << "Links rigidly fixed to a chain link are part of its rigid body, which is what the holds identify. Their `<inertial>` "
          "was removed and the whole body's mass, centre of mass and (nominal) rotational inertia written into the chain link:";
    for (const auto& l : d.cleared_links) md << " `" << printable(l) << "`";
    md << ".\n";
  }
  if (!d.folded_joints.empty()) {
    md << "\nThe bodies below joints off the chain (";
    for (std::size_t k = 0; k < d.folded_joints.size(); ++k) md << (k ? ", " : "") << "`" << printable(d.folded_joints[k]) << "`";
    md << ") were taken as known: their load was subtracted from every hold and their `<inertial>` elements left as they were.\n";
  }
}

void accelerometerSection(std::ostream& md, const ReportData& d) {
  md << "\n## Accelerometer\n\n";
  if (d.mounting_estimated || d.bias_estimated) {
    md << "Estimated with the masses (Gauss-Newton, " << d.mounting.iterations << " iterations"
       << (d.mounting.converged ? "" : ", not converged") << "):\n\n";
    md << "- sensor-rpy: " << fmt(d.rpy.x(), "%.6f") << "," << fmt(d.rpy.y(), "%.6f") << "," << fmt(d.rpy.z(), "%.6f") << " rad\n";
    if (d.bias_estimated)
      md << "- sensor-bias: " << fmt(d.mounting.bias.x(), "%.5f") << "," << fmt(d.mounting.bias.y(), "%.5f") << ","
         << fmt(d.mounting.bias.z(), "%.5f") << " m/s² (sensor frame)\n";
    if (d.mounting.unobservable_rotation > 0)
      md << "- " << d.mounting.unobservable_rotation << " axis of the rotation could not be seen by these holds (level holds fix "
            "gravity's direction, not the turn about it) and stayed as given.\n";
    if (d.mounting.unobservable_bias > 0) md << "- " << d.mounting.unobservable_bias << " bias component(s) could not be separated from the masses and stayed 0.\n";
  } else {
    md << "Mounting as given: sensor-rpy " << fmt(d.rpy.x(), "%.6f") << "," << fmt(d.rpy.y(), "%.6f") << "," << fmt(d.rpy.z(), "%.6f")
       << " rad, no bias.\n";
  }
}

void closingSections(std::ostream& md, const ReportData& d) {
  if (!d.warnings.empty()) {
    md << "\n## Warnings\n\n";
    for (const auto& w : d.warnings) md << "- " << printable(w) << "\n";
  }
  md << "\n## What the model leaves out\n\nStatic holds measure gravity only: rotational inertia, friction and cable forces are "
        "not identified. Friction that held a pose biases its torque; approaching each pose from both sides lets it cancel.\n";
}

}  // namespace

std::string writeReport(const std::string& path, const ReportData& d) {
  const std::string stem = withoutExtension(path);
  const std::string json_path = stem + ".json", png_path = stem + ".png";
  writeJson(json_path, d);
  const bool plotted = runPlot(json_path, png_path);
  std::ostringstream md;
  summarySection(md, d);
  holdsSection(md, d, plotted, json_path, png_path);
  parametersSection(md, d);
  combinationsSection(md, d);
  sideBranchesSection(md, d);
  accelerometerSection(md, d);
  closingSections(md, d);
  std::ofstream out(path);
  out << md.str();
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  return plotted ? std::string() : "no PNG: python3 with matplotlib did not run";
}

}  // namespace gravcomp::identify
