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
#include "gravcomp/identify_run.hpp"
#include "gravcomp/identify_summary.hpp"
#include "gravcomp/urdf.hpp"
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
    "  --friction           each joint's static friction, half the torque difference of holds taken in pairs\n"
    "                       (the holds file's pair and side columns, from --target identify); prints\n"
    "                       friction: f1,f2,... and friction-sigma: s1,s2,... (over the pairs), N m or N;\n"
    "                       each against the identified model (so the base may tilt between a pair's\n"
    "                       holds), and the masses identified with it taken out of every sided hold\n"
    "  --out-urdf           the nominal URDF with the chain links' <inertial> mass and origin identified\n"
    "  --report             markdown report, with REPORT.json and REPORT.png (matplotlib) beside it\n";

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

// What the run reads: the nominal URDF and every hold of the chain it gives.
struct Inputs {
  std::string urdf_path, urdf_xml;
  UrdfOptions urdf_options;
  std::vector<identification::Hold> holds;
  std::vector<std::string> joint_names;
};

Inputs readInputs(const cli::CommandLine& o) {
  Inputs in;
  const std::string urdf_path = o.at("urdf");
  in.urdf_path = urdf_path;
  const UrdfOptions urdf_options = cli::urdfOptions(o);
  in.urdf_options = urdf_options;
  in.urdf_xml = readUrdfText(urdf_path);  // bounded: a device such as /dev/zero is refused
  const Chain<double, Dynamic> chain(specFromUrdfString(in.urdf_xml, urdf_options, urdf_path));
  long first_pair = 0;  // a pair belongs to its file: each file's are numbered after the last one's
  for (const std::string& path : o.all("holds")) {
    auto more = identification::readHolds(path, chain);
    long last = -1;
    for (identification::Hold& h : more) {
      last = std::max(last, h.pair);
      if (h.pair >= 0) h.pair += first_pair;
    }
    first_pair += last + 1;
    in.holds.insert(in.holds.end(), more.begin(), more.end());
  }
  in.joint_names = chain.jointNames();
  return in;
}

IdentifyOptions identifyOptions(const cli::CommandLine& o) {
  IdentifyOptions options;
  if (o.count("sensor-rpy")) {
    const auto v = cli::parseNumbers("sensor-rpy", o.at("sensor-rpy"), 3);
    options.sensor_rpy = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  options.estimate_mounting = o.count("estimate-mounting") > 0;
  options.estimate_bias = o.count("estimate-bias") > 0;
  options.offsets = o.count("offsets") > 0;
  options.friction = o.count("friction") > 0;
  return options;
}

// The identified URDF, written only when it reproduces the identification; false otherwise.
bool writeUrdf(const std::string& path, const IdentifyOutcome& outcome) {
  if (!outcome.written_ok) {
    std::cerr << "gravcomp-identify: the written URDF gives torques " << outcome.written.worst_mismatch
              << " away from the identified model; nothing written\n";
    return false;
  }
  std::ofstream out(path, std::ios::binary);
  out << outcome.written.xml;
  out.close();
  if (!out) throw UsageError("cannot write '" + printable(path) + "'");
  return true;
}

void writeReportFiles(const cli::CommandLine& o, const IdentifyOutcome& outcome) {
  identify::ReportData report;
  report.urdf = o.at("urdf");
  report.out_urdf = o.at("out-urdf");
  report.holds_files = o.all("holds");
  report.joint_names = outcome.joint_names;
  report.link_names = outcome.link_names;
  report.result = outcome.result;
  report.rms_before = outcome.rms_before;
  report.rms_after = outcome.rms_after;
  report.largest_torque = outcome.largest_torque;
  report.held_out_rms = outcome.held_out_rms;
  report.held_out_worst = outcome.held_out_worst;
  report.folds = outcome.folds;
  report.mounting_estimated = outcome.mounting_estimated;
  report.bias_estimated = outcome.bias_estimated;
  report.mounting = outcome.mounting;
  report.rpy = outcome.sensor_rpy;
  report.cleared_links = outcome.written.cleared_links;
  report.folded_joints = outcome.folded_joints;
  report.warnings = outcome.written.warnings;
  const std::string note = identify::writeReport(o.at("report"), report);
  std::printf("wrote %s%s\n", printable(o.at("report")).c_str(), note.empty() ? "" : (" (" + note + ")").c_str());
}

// "friction: f1,f2,..." and "friction-sigma: s1,s2,..." in the joints' order, %.6g each.
void printFriction(const identification::StaticFriction& f) {
  std::string values, sigmas;
  char number[40];
  for (Eigen::Index j = 0; j < f.friction.size(); ++j) {
    std::snprintf(number, sizeof number, "%s%.6g", j ? "," : "", f.friction[j]);
    values += number;
    std::snprintf(number, sizeof number, "%s%.6g", j ? "," : "", f.sigma[j]);
    sigmas += number;
  }
  std::printf("friction: %s\nfriction-sigma: %s\nfriction-pairs: %d\n", values.c_str(), sigmas.c_str(), f.pairs);
}

int run(int argc, char** argv) {
  const cli::CommandLine o = cli::parseOptions(
      argc, argv, {"urdf", "tip", "base", "strict", "holds", "sensor-rpy", "estimate-mounting", "estimate-bias", "offsets", "out-urdf", "report", "friction", "help"},
      {"strict", "estimate-mounting", "estimate-bias", "offsets", "friction"}, {"holds"});
  if (o.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!o.count("urdf")) throw UsageError("--urdf NOMINAL.urdf is required");
  if (!o.count("holds")) throw UsageError("--holds FILE.csv is required (one or more)");
  if (!o.count("out-urdf")) throw UsageError("--out-urdf IDENTIFIED.urdf is required");
  checkOutputs(o.at("urdf"), o.at("out-urdf"), o.count("report") ? o.at("report") : std::string());
  const Inputs in = readInputs(o);
  const IdentifyOutcome outcome = identifyFromHolds(in.urdf_xml, in.urdf_path, in.urdf_options, in.holds, identifyOptions(o));
  if (!writeUrdf(o.at("out-urdf"), outcome)) return 1;
  const std::string summary = identifySummary(outcome);
  std::fwrite(summary.data(), 1, summary.size(), stdout);
  if (o.count("friction")) printFriction(outcome.friction);
  std::printf("wrote %s\n", printable(o.at("out-urdf")).c_str());
  if (o.count("report")) writeReportFiles(o, outcome);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::runReportingErrors("gravcomp-identify", &run, argc, argv, " (see --help)"); }
