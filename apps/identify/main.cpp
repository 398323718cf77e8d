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
#include "identified_model.hpp"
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

// What the run reads: the nominal URDF, the chain it gives, and every hold.
struct Inputs {
  std::string urdf_path, urdf_xml;
  UrdfOptions urdf_options;
  ChainSpec spec;
  std::vector<identification::Hold> holds;
};

Inputs readInputs(const cli::CommandLine& o) {
  Inputs in;
  const std::string urdf_path = o.at("urdf");
  in.urdf_path = urdf_path;
  const UrdfOptions urdf_options = cli::urdfOptions(o);
  in.urdf_options = urdf_options;
  in.urdf_xml = readUrdfText(urdf_path);  // bounded: a device such as /dev/zero is refused
  in.spec = specFromUrdfString(in.urdf_xml, urdf_options, urdf_path);
  const Chain<double, Dynamic> chain(in.spec);
  for (const std::string& path : o.all("holds")) {
    const auto more = identification::readHolds(path, chain);
    in.holds.insert(in.holds.end(), more.begin(), more.end());
  }
  return in;
}

// The accelerometer's mounting R_BS and bias: as given, or estimated with the masses.
struct Sensor {
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
};

Sensor findSensor(const cli::CommandLine& o, Chain<double, Dynamic>& chain, const std::vector<identification::Hold>& holds,
                  const identification::Settings& settings, identify::ReportData& report) {
  Sensor sensor;
  if (o.count("sensor-rpy")) {
    const auto v = cli::parseNumbers("sensor-rpy", o.at("sensor-rpy"), 3);
    sensor.rpy = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  sensor.rotation = rotationFromRpy(sensor.rpy[0], sensor.rpy[1], sensor.rpy[2]);
  report.mounting_estimated = o.count("estimate-mounting") > 0;
  report.bias_estimated = o.count("estimate-bias") > 0;
  if (report.mounting_estimated || report.bias_estimated) {
    identification::MountingSettings ms;
    ms.estimate_rotation = report.mounting_estimated;
    ms.estimate_bias = report.bias_estimated;
    ms.initial_rotation = sensor.rotation;
    report.mounting = identification::estimateMounting(chain, holds, settings, ms);
    sensor.rotation = report.mounting.rotation;
    sensor.bias = report.mounting.bias;
    sensor.rpy = rpyFromRotation(sensor.rotation);
  }
  return sensor;
}

// Residuals per joint, before and after, straight from the holds.
Fit residualsPerJoint(Chain<double, Dynamic>& chain, const std::vector<identification::Hold>& holds, const identification::Result& result,
                      const identification::Settings& settings, const Sensor& sensor) {
  const int n = chain.size();
  const identification::MassIdentifier<Dynamic> nominal_model(chain, settings);
  Fit fit{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  identification::HoldPredictor predicted(chain, sensor.rotation, sensor.bias);
  for (const auto& h : holds) {
    fit.rms_before += (h.tau - predicted(nominal_model.nominal(), h)).cwiseAbs2();
    fit.rms_after += (h.tau - predicted(result.theta, h)).cwiseAbs2();
    fit.largest = fit.largest.cwiseMax(h.tau.cwiseAbs());
  }
  fit.rms_before = (fit.rms_before / static_cast<double>(holds.size())).cwiseSqrt();
  fit.rms_after = (fit.rms_after / static_cast<double>(holds.size())).cwiseSqrt();
  return fit;
}

// The identified URDF, written only when it reproduces the identification; false otherwise.
bool writeUrdf(const std::string& path, const Inputs& in, const identification::Result& result, const Sensor& sensor,
               identify::WrittenModel& written) {
  written = identify::writeIdentifiedUrdf(in.urdf_xml, in.urdf_path, in.urdf_options, in.spec, result.theta, result.length_scale,
                                          in.holds, sensor.rotation, sensor.bias);
  double scale = 1.0;
  for (const auto& h : in.holds) scale = std::max(scale, h.tau.cwiseAbs().maxCoeff());
  if (!(written.worst_mismatch <= 1e-9 * scale)) {
    std::cerr << "gravcomp-identify: the written URDF gives torques " << written.worst_mismatch
              << " away from the identified model; nothing written\n";
    return false;
  }
  std::ofstream out(path, std::ios::binary);
  out << written.xml;
  out.close();
  if (!out) throw UsageError("cannot write '" + printable(path) + "'");
  return true;
}

void printFit(const Chain<double, Dynamic>& chain, const identification::Result& result, const Fit& fit, const identify::ReportData& report) {
  std::printf("gravcomp-identify: %d holds (%d tilted), %d parameters, rank %d (level holds alone: %d)%s\n", result.holds,
              result.tilted_holds, result.parameter_count, result.rank, result.rank_level,
              result.rankDeficient() ? ": rank-deficient, the rest stays nominal" : "");
  std::printf("condition number %.4g (level holds alone: %s)\n", result.condition,
              result.rank_level > 0 ? (std::to_string(result.condition_level) + " over " + std::to_string(result.rank_level) + " directions").c_str() : "none");
  std::printf("%-24s %14s %14s %14s%s\n", "joint", "largest |tau|", "RMS nominal", "RMS identified", report.folds ? "   RMS held out" : "");
  for (int i = 0; i < chain.size(); ++i) {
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
  for (const auto& f : result.fixes) std::printf("physical: %s\n", identify::physicalFixText(f, chain.linkNames()).c_str());
}

void printSensor(const identification::Result& result, const identify::ReportData& report, const Sensor& sensor) {
  if ((report.mounting_estimated || report.bias_estimated) && report.mounting.holds_used < result.holds)
    std::printf("the mounting was estimated from %d evenly spaced holds of %d\n", report.mounting.holds_used, result.holds);
  if (report.mounting_estimated) {
    std::printf("sensor-rpy: %.12g,%.12g,%.12g\n", sensor.rpy[0], sensor.rpy[1], sensor.rpy[2]);
    if (report.mounting.unobservable_rotation > 0)
      std::printf("warning: %d axis of the mounting is not seen by these holds (tilt the base in more directions)\n",
                  report.mounting.unobservable_rotation);
  }
  if (report.bias_estimated) std::printf("sensor-bias: %.12g,%.12g,%.12g\n", sensor.bias[0], sensor.bias[1], sensor.bias[2]);
  if ((report.mounting_estimated || report.bias_estimated) && !report.mounting.converged)
    std::printf("warning: the mounting estimate did not converge in %d iterations\n", report.mounting.iterations);
}

// What happened, on stdout.
void printSummary(const cli::CommandLine& o, const Chain<double, Dynamic>& chain, const identification::Result& result, const Fit& fit,
                  const identify::ReportData& report, const identify::WrittenModel& written, const Sensor& sensor, bool offsets) {
  printFit(chain, result, fit, report);
  for (const auto& w : written.warnings) std::printf("warning: %s\n", w.c_str());
  if (offsets) {
    const int n = chain.size();
    std::printf("offsets:");
    for (int i = 0; i < n; ++i) std::printf("%s%.9g", i ? "," : " ", result.theta[4 * n + i]);
    std::printf(" (N m or N per joint; add them to the compensation, a URDF cannot carry them)\n");
  }
  printSensor(result, report, sensor);
  std::printf("wrote %s\n", printable(o.at("out-urdf")).c_str());
}

void writeReportFiles(const cli::CommandLine& o, const Chain<double, Dynamic>& chain, const identification::Result& result, const Fit& fit,
                      const identify::WrittenModel& written, const Sensor& sensor, identify::ReportData& report) {
  report.urdf = o.at("urdf");
  report.out_urdf = o.at("out-urdf");
  report.holds_files = o.all("holds");
  report.joint_names = chain.jointNames();
  report.link_names = chain.linkNames();
  report.result = result;
  report.rms_before = fit.rms_before;
  report.rms_after = fit.rms_after;
  report.largest_torque = fit.largest;
  report.rpy = sensor.rpy;
  report.cleared_links = written.cleared_links;
  for (int k = 0; k < chain.foldedCount(); ++k) report.folded_joints.push_back(chain.foldedName(k));
  report.warnings = written.warnings;
  const std::string note = identify::writeReport(o.at("report"), report);
  std::printf("wrote %s%s\n", printable(o.at("report")).c_str(), note.empty() ? "" : (" (" + note + ")").c_str());
}

// Held out: 5-fold cross-validation (the mounting as found on all holds), given enough holds.
constexpr int kFolds = 5;
constexpr std::size_t kFewestHoldsToHoldOut = 10;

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
  checkOutputs(o.at("urdf"), o.at("out-urdf"), o.count("report") ? o.at("report") : std::string());
  const Inputs in = readInputs(o);
  Chain<double, Dynamic> chain(in.spec);
  identification::Settings settings;
  settings.offsets = o.count("offsets") > 0;

  identify::ReportData report;
  const Sensor sensor = findSensor(o, chain, in.holds, settings, report);
  std::vector<std::size_t> all(in.holds.size());
  for (std::size_t k = 0; k < in.holds.size(); ++k) all[k] = k;
  const identification::Result result = identification::identifyHolds(chain, in.holds, all, settings, sensor.rotation, sensor.bias);
  const Fit fit = residualsPerJoint(chain, in.holds, result, settings, sensor);
  if (in.holds.size() >= kFewestHoldsToHoldOut) {
    const identification::CrossValidation held_out = identification::crossValidate(chain, in.holds, settings, sensor.rotation, sensor.bias, kFolds);
    report.folds = held_out.folds;
    report.held_out_rms = held_out.rms;
    report.held_out_worst = held_out.worst;
  }
  identify::WrittenModel written;
  if (!writeUrdf(o.at("out-urdf"), in, result, sensor, written)) return 1;
  printSummary(o, chain, result, fit, report, written, sensor, settings.offsets);
  if (o.count("report")) writeReportFiles(o, chain, result, fit, written, sensor, report);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::runReportingErrors("gravcomp-identify", &run, argc, argv, " (see --help)"); }
