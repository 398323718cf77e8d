// gravcomp-identify: a robot's link masses and centres of mass (and optionally its accelerometer's
// mounting and bias, and a torque offset per joint) from static holds, written back into its URDF.
//
//   gravcomp-identify --urdf NOMINAL.urdf [--tip LINK] [--base LINK] --holds FILE.csv [--holds MORE.csv ...]
//                     [--sensor-rpy r,p,y] [--estimate-mounting] [--estimate-bias] [--offsets]
//                     --out-urdf IDENTIFIED.urdf [--report REPORT.md]
//
// Exit status: 0 done; 1 the written URDF does not reproduce the identification (a bug: please
// report it); 2 bad arguments, a bad URDF or a bad holds file (one line on stderr).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command_line.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "gravcomp/urdf.hpp"
#include "holds_csv.hpp"
#include "identified_model.hpp"
#include "predictor.hpp"
#include "report.hpp"
#include "urdf_arguments.hpp"

namespace {

using namespace gravcomp;
using cli::UsageError;

const char* kUsage =
    "usage: gravcomp-identify --urdf NOMINAL.urdf [--tip LINK] [--base LINK] --holds FILE.csv [--holds MORE.csv ...]\n"
    "                         [--sensor-rpy r,p,y] [--estimate-mounting] [--estimate-bias] [--offsets]\n"
    "                         --out-urdf IDENTIFIED.urdf [--report REPORT.md]\n"
    "  --holds   CSV, one header row, one row per static hold: q_<joint> and tau_<joint> for every chain joint\n"
    "            (rad or m; N m or N, the torque that held the pose), f_x,f_y,f_z (the accelerometer's specific\n"
    "            force in its own frame, m/s^2; level and at rest about 0,0,9.81), optionally q_<folded joint>\n"
    "  --sensor-rpy         the accelerometer's mounting (rad, URDF roll-pitch-yaw), default level; the start\n"
    "                       for --estimate-mounting\n"
    "  --estimate-mounting  estimate the mounting rotation with the masses; prints sensor-rpy: r,p,y\n"
    "  --estimate-bias      estimate a constant bias (sensor frame); prints sensor-bias: bx,by,bz\n"
    "  --offsets            estimate a constant torque offset per joint (printed; a URDF cannot carry it)\n"
    "  --out-urdf           the nominal URDF with the chain links' <inertial> mass and origin identified\n"
    "  --report             markdown report, with REPORT.json and REPORT.png (matplotlib) beside it\n";

struct Fit {
  Eigen::VectorXd rms_before, rms_after, largest;
};

Eigen::Vector3d gravityOf(const identification::Hold& h, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias) {
  return identification::apparentGravity(rotation, bias, h.specific_force);
}

identification::Result identifyHolds(Chain<double, Dynamic>& chain, const std::vector<identification::Hold>& holds,
                                     const std::vector<std::size_t>& which, const identification::Settings& settings,
                                     const Eigen::Matrix3d& rotation, const Eigen::Vector3d& bias) {
  // Every hold's regressor in one batch, then each folded into the identifier in turn.
  const int n = chain.size();
  const Eigen::Index per_hold = kParametersPerLink * n, count = static_cast<Eigen::Index>(which.size());
  Eigen::MatrixXd q(n, count), y(n, per_hold * count);
  Eigen::Matrix3Xd g(3, count);
  for (Eigen::Index c = 0; c < count; ++c) {
    const identification::Hold& hold = holds[which[static_cast<std::size_t>(c)]];
    if (hold.q.size() != n) throw UsageError("hold " + std::to_string(which[static_cast<std::size_t>(c)] + 1) + " has the wrong number of joints");
    q.col(c) = hold.q;
    g.col(c) = gravityOf(hold, rotation, bias);
  }
  BatchWorkspace<double> batch(chain);
  // When the batch could not compute a hold (its block is zero), every hold goes through addHold
  // instead, which computes its own regressor and refuses the bad one as before.
  const bool all_computed = regressorBatch(chain, batch, q, g, y) == Status::Ok;
  identification::MassIdentifier<Dynamic> identifier(chain, settings);
  for (Eigen::Index c = 0; c < count; ++c) {
    const std::size_t k = which[static_cast<std::size_t>(c)];
    for (const auto& [index, value] : holds[k].folded) (void)chain.setFoldedJoint(index, value);
    const Status status = all_computed ? identifier.addHoldWithRegressor(y.middleCols(per_hold * c, per_hold), g.col(c), holds[k].tau)
                                       : identifier.addHold(holds[k].q, g.col(c), holds[k].tau);
    if (status != Status::Ok) throw UsageError("hold " + std::to_string(k + 1) + " could not be used (a non-finite value)");
  }
  return identifier.solve();
}

// Every file this run writes, checked before anything is: a directory that exists, not a
// directory itself, and no two the same (nor the nominal URDF, for the report's files).
void checkOutputs(const std::string& urdf, const std::string& out_urdf, const std::string& report) {
  namespace fs = std::filesystem;
  const auto canonical = [](const std::string& path) {
    std::error_code ignored;
    return fs::weakly_canonical(fs::absolute(path, ignored), ignored);
  };
  const auto writable = [](const std::string& option, const std::string& path) {
    std::error_code ignored;
    if (fs::is_directory(path, ignored)) throw UsageError(option + " '" + printable(path) + "' is a directory");
    const fs::path parent = fs::absolute(path, ignored).parent_path();
    if (!fs::is_directory(parent, ignored)) throw UsageError(option + " '" + printable(path) + "': no directory " + printable(parent.string()));
  };
  writable("--out-urdf", out_urdf);
  if (report.empty()) return;
  writable("--report", report);
  const std::string stem = fs::path(report).replace_extension().string();
  const std::string ext = fs::path(report).extension().string();
  if (ext == ".json" || ext == ".png")
    throw UsageError("--report names the markdown file (REPORT.md); its .json and .png are written beside it");
  for (const std::string& written : {report, stem + ".json", stem + ".png"})
    for (const std::string& other : {out_urdf, urdf})
      if (canonical(written) == canonical(other))
        throw UsageError("--report would overwrite '" + printable(other) + "' (it writes " + printable(stem) + ".md, .json and .png)");
}

int run(int argc, char** argv) {
  const cli::CommandLine o = cli::parseOptions(
      argc, argv, {"urdf", "tip", "base", "strict", "holds", "sensor-rpy", "estimate-mounting", "estimate-bias", "offsets", "out-urdf", "report", "help"},
      {"strict", "estimate-mounting", "estimate-bias", "offsets"}, {"holds"});
  if (o.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!o.count("urdf")) throw UsageError("--urdf NOMINAL.urdf is required");
  if (!o.count("holds")) throw UsageError("--holds FILE.csv is required (one or more)");
  if (!o.count("out-urdf")) throw UsageError("--out-urdf IDENTIFIED.urdf is required");
  const std::string urdf_path = o.at("urdf");
  checkOutputs(urdf_path, o.at("out-urdf"), o.count("report") ? o.at("report") : std::string());
  const UrdfOptions urdf_options = cli::urdfOptions(o);
  const std::string urdf_text = readUrdfText(urdf_path);  // bounded: a device such as /dev/zero is refused
  const ChainSpec spec = specFromUrdfString(urdf_text, urdf_options, urdf_path);
  Chain<double, Dynamic> chain(spec);
  const int n = chain.size();

  std::vector<identification::Hold> holds;
  for (const std::string& path : o.all("holds")) {
    const auto more = identify::readHolds(path, chain);
    holds.insert(holds.end(), more.begin(), more.end());
  }
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (o.count("sensor-rpy")) {
    const auto v = cli::parseNumbers("sensor-rpy", o.at("sensor-rpy"), 3);
    rpy = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  Eigen::Matrix3d rotation = rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  identification::Settings settings;
  settings.offsets = o.count("offsets") > 0;

  identify::ReportData report;
  report.mounting_estimated = o.count("estimate-mounting") > 0;
  report.bias_estimated = o.count("estimate-bias") > 0;
  if (report.mounting_estimated || report.bias_estimated) {
    identification::MountingSettings ms;
    ms.estimate_rotation = report.mounting_estimated;
    ms.estimate_bias = report.bias_estimated;
    ms.initial_rotation = rotation;
    report.mounting = identification::estimateMounting(chain, holds, settings, ms);
    rotation = report.mounting.rotation;
    bias = report.mounting.bias;
    rpy = rpyFromRotation(rotation);
  }

  std::vector<std::size_t> all(holds.size());
  for (std::size_t k = 0; k < holds.size(); ++k) all[k] = k;
  const identification::Result result = identifyHolds(chain, holds, all, settings, rotation, bias);

  // Residuals per joint, before and after, straight from the holds.
  const identification::MassIdentifier<Dynamic> nominal_model(chain, settings);
  Fit fit{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  identify::Predictor predicted(chain, rotation, bias);
  for (const auto& h : holds) {
    fit.rms_before += (h.tau - predicted(nominal_model.nominal(), h)).cwiseAbs2();
    fit.rms_after += (h.tau - predicted(result.theta, h)).cwiseAbs2();
    fit.largest = fit.largest.cwiseMax(h.tau.cwiseAbs());
  }
  fit.rms_before = (fit.rms_before / static_cast<double>(holds.size())).cwiseSqrt();
  fit.rms_after = (fit.rms_after / static_cast<double>(holds.size())).cwiseSqrt();

  // Held out: 5-fold cross-validation (the mounting as found on all holds).
  if (holds.size() >= 10) {
    report.folds = 5;
    report.held_out_rms = Eigen::VectorXd::Zero(n);
    for (int fold = 0; fold < report.folds; ++fold) {
      std::vector<std::size_t> training;
      for (std::size_t k = 0; k < holds.size(); ++k)
        if (static_cast<int>(k % report.folds) != fold) training.push_back(k);
      const identification::Result part = identifyHolds(chain, holds, training, settings, rotation, bias);
      for (std::size_t k = static_cast<std::size_t>(fold); k < holds.size(); k += static_cast<std::size_t>(report.folds)) {
        const Eigen::VectorXd e = holds[k].tau - predicted(part.theta, holds[k]);
        report.held_out_rms += e.cwiseAbs2();
        report.held_out_worst = std::max(report.held_out_worst, e.cwiseAbs().maxCoeff());
      }
    }
    report.held_out_rms = (report.held_out_rms / static_cast<double>(holds.size())).cwiseSqrt();
  }

  const identify::WrittenModel written = identify::writeIdentifiedUrdf(urdf_text, urdf_path, urdf_options, spec, result.theta,
                                                                       result.length_scale, holds, rotation, bias);
  double scale = 1.0;
  for (const auto& h : holds) scale = std::max(scale, h.tau.cwiseAbs().maxCoeff());
  if (!(written.worst_mismatch <= 1e-9 * scale)) {
    std::cerr << "gravcomp-identify: the written URDF gives torques " << written.worst_mismatch
              << " away from the identified model; nothing written\n";
    return 1;
  }
  {
    std::ofstream out(o.at("out-urdf"), std::ios::binary);
    out << written.xml;
    out.close();
    if (!out) throw UsageError("cannot write '" + printable(o.at("out-urdf")) + "'");
  }

  // What happened, on stdout.
  std::printf("gravcomp-identify: %d holds (%d tilted), %d parameters, rank %d (level holds alone: %d)%s\n", result.holds,
              result.tilted_holds, result.parameter_count, result.rank, result.rank_level,
              result.rankDeficient() ? ": rank-deficient, the rest stays nominal" : "");
  std::printf("condition number %.4g (level holds alone: %s)\n", result.condition,
              result.rank_level > 0 ? (std::to_string(result.condition_level) + " over " + std::to_string(result.rank_level) + " directions").c_str() : "none");
  std::printf("%-24s %14s %14s %14s%s\n", "joint", "largest |tau|", "RMS nominal", "RMS identified", report.folds ? "   RMS held out" : "");
  for (int i = 0; i < n; ++i) {
    std::printf("%-24s %14.6g %14.6g %14.6g", printable(chain.jointNames()[static_cast<std::size_t>(i)]).c_str(), fit.largest[i],
                fit.rms_before[i], fit.rms_after[i]);
    if (report.folds) std::printf(" %14.6g", report.held_out_rms[i]);
    std::printf("\n");
  }
  for (const auto& p : result.parameters)
    std::printf("  %-28s nominal %12.6g  identified %12.6g  sigma %10.3g  determined %.2f\n", printable(p.name).c_str(), p.nominal,
                p.value, p.sigma, p.determined);
  for (const auto& c : result.tilt_only) std::printf("identified only thanks to the tilted holds: %s\n", c.text.c_str());
  for (const auto& c : result.kept_nominal) std::printf("kept nominal (the holds cannot see it): %s\n", c.text.c_str());
  for (const auto& f : result.fixes) std::printf("physical: %s\n", f.reason.c_str());
  for (const auto& w : written.warnings) std::printf("warning: %s\n", w.c_str());
  if (settings.offsets) {
    std::printf("offsets:");
    for (int i = 0; i < n; ++i) std::printf("%s%.9g", i ? "," : " ", result.theta[4 * n + i]);
    std::printf(" (N m or N per joint; add them to the compensation, a URDF cannot carry them)\n");
  }
  if ((report.mounting_estimated || report.bias_estimated) && report.mounting.holds_used < result.holds)
    std::printf("the mounting was estimated from %d evenly spaced holds of %d\n", report.mounting.holds_used, result.holds);
  if (report.mounting_estimated) {
    std::printf("sensor-rpy: %.12g,%.12g,%.12g\n", rpy[0], rpy[1], rpy[2]);
    if (report.mounting.unobservable_rotation > 0)
      std::printf("warning: %d axis of the mounting is not seen by these holds (tilt the base in more directions)\n",
                  report.mounting.unobservable_rotation);
  }
  if (report.bias_estimated) std::printf("sensor-bias: %.12g,%.12g,%.12g\n", bias[0], bias[1], bias[2]);
  if ((report.mounting_estimated || report.bias_estimated) && !report.mounting.converged)
    std::printf("warning: the mounting estimate did not converge in %d iterations\n", report.mounting.iterations);
  std::printf("wrote %s\n", printable(o.at("out-urdf")).c_str());

  if (o.count("report")) {
    report.urdf = urdf_path;
    report.out_urdf = o.at("out-urdf");
    report.holds_files = o.all("holds");
    report.joint_names = chain.jointNames();
    report.result = result;
    report.rms_before = fit.rms_before;
    report.rms_after = fit.rms_after;
    report.largest_torque = fit.largest;
    report.rpy = rpy;
    report.cleared_links = written.cleared_links;
    for (int k = 0; k < chain.foldedCount(); ++k) report.folded_joints.push_back(chain.foldedName(k));
    report.warnings = written.warnings;
    const std::string note = identify::writeReport(o.at("report"), report);
    std::printf("wrote %s%s\n", printable(o.at("report")).c_str(), note.empty() ? "" : (" (" + note + ")").c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::runReportingErrors("gravcomp-identify", &run, argc, argv, " (see --help)"); }
