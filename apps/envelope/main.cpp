// gravcomp-envelope: the worst-case static holding torque of each joint (and motor) of an arm on
// a moving base, for sizing actuators.
//
//   gravcomp-envelope (--urdf FILE [--tip LINK] [--base LINK] | --model raven-left|raven-right)
//                     --tilt-max DEG [--accel-vertical MIN,MAX] [--accel-horizontal MAX]
//                     [--payload LINK,KG_MAX] [--grid N] [--plot FILE.png] [--json FILE]
//
// Exit 2 with one line on bad input.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "command_line.hpp"
#include "envelope_plot.hpp"
#include "gravcomp/envelope.hpp"
#include "gravcomp/envelope_report.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "python_plot.hpp"
#include "urdf_arguments.hpp"

namespace {

using gravcomp::cli::UsageError;
constexpr double kDeg = M_PI / 180.0;

const char* kUsage =
    "usage: gravcomp-envelope (--urdf FILE [--tip LINK] [--base LINK] [--strict] | --model raven-left|raven-right)\n"
    "                         --tilt-max DEG [--accel-vertical MIN,MAX] [--accel-horizontal MAX]\n"
    "                         [--payload LINK,KG_MAX] [--grid N] [--folded NAME=VALUE,...]\n"
    "                         [--plot FILE.png] [--json FILE]\n"
    "  --tilt-max          the base tilts by up to DEG (0..90) about any horizontal axis\n"
    "  --accel-vertical    the base's vertical acceleration, up positive (m/s^2; default 0,0)\n"
    "  --accel-horizontal  the largest horizontal acceleration, any direction (m/s^2; default 0)\n"
    "  --payload           a point payload of 0..KG_MAX at chain link LINK's origin, or at the tool point (LINK = tool)\n"
    "  --grid              sweep points per joint (default 16; beyond 131072 configurations, that many Halton points)\n"
    "  --plot              each joint's worst case against the tilt limit, 0..DEG (matplotlib)\n"
    "  --json              {\"joints\": [{\"name\", \"worst_torque\", \"q\", \"gravity_base\"}, ...], ...}\n"
    "Static holding only: the base's rotation rates and the arm's own motion are not included.\n";

struct Model {
  gravcomp::ChainSpec spec;
  std::string label;
  Eigen::MatrixXd motor_map;  // T^-T when the model has a transmission
};

Model loadModel(const gravcomp::cli::CommandLine& options) {
  if (options.count("urdf") == options.count("model")) throw UsageError("give exactly one of --urdf FILE or --model NAME");
  Model m;
  if (options.count("model")) {
    for (const std::string& name : gravcomp::cli::kUrdfOptionNames)
      if (options.count(name)) throw UsageError("--" + name + " goes with --urdf, not --model");
    const std::string& name = options.at("model");
    if (name != "raven-left" && name != "raven-right") throw UsageError("unknown model '" + gravcomp::printable(name) + "' (known: raven-left, raven-right)");
    m.spec = gravcomp::raven::spec(name == "raven-left" ? gravcomp::raven::Arm::Left : gravcomp::raven::Arm::Right);
    m.label = "RAVEN II " + std::string(name == "raven-left" ? "left" : "right") + " arm";
    m.motor_map = gravcomp::raven::motorTransmission().inverse().transpose();
    return m;
  }
  m.spec = gravcomp::specFromUrdfFile(options.at("urdf"), gravcomp::cli::urdfOptions(options));
  m.label = gravcomp::printable(options.at("urdf"));
  return m;
}

gravcomp::BaseMotionLimits bounds(const gravcomp::cli::CommandLine& options) {
  if (!options.count("tilt-max")) throw UsageError("--tilt-max DEG is required (0 for a level base)");
  gravcomp::BaseMotionLimits b;
  const double tilt = gravcomp::cli::parseNumbers("tilt-max", options.at("tilt-max"), 1)[0];
  if (tilt < 0.0 || tilt > 90.0) throw UsageError("--tilt-max must be 0 to 90 degrees, got " + options.at("tilt-max"));
  b.tilt_max = tilt * kDeg;
  if (options.count("accel-vertical")) {
    const auto v = gravcomp::cli::parseNumbers("accel-vertical", options.at("accel-vertical"), 2);
    if (v[0] > v[1]) throw UsageError("--accel-vertical is MIN,MAX with MIN <= MAX, got " + options.at("accel-vertical"));
    b.vertical_min = v[0];
    b.vertical_max = v[1];
  }
  if (options.count("accel-horizontal")) {
    b.horizontal_max = gravcomp::cli::parseNumbers("accel-horizontal", options.at("accel-horizontal"), 1)[0];
    if (b.horizontal_max < 0.0) throw UsageError("--accel-horizontal is a magnitude: 0 or more, got " + options.at("accel-horizontal"));
  }
  if (const std::string problem = gravcomp::checkBounds(b); !problem.empty()) throw UsageError(problem);
  return b;
}

void payload(const gravcomp::cli::CommandLine& options, const gravcomp::Chain<double, gravcomp::Dynamic>& chain,
             const Eigen::Vector3d& tool_point, gravcomp::EnvelopeOptions& e) {
  if (!options.count("payload")) return;
  const std::string& text = options.at("payload");
  const std::size_t comma = text.rfind(',');
  if (comma == std::string::npos || comma == 0) throw UsageError("--payload is LINK,KG_MAX, got '" + gravcomp::printable(text) + "'");
  const std::string link = text.substr(0, comma);
  const double mass = gravcomp::cli::parseNumbers("payload", text.substr(comma + 1), 1)[0];
  if (mass < 0.0 || mass > 1e6) throw UsageError("--payload: the mass must be 0 to 1e6 kg, got " + text.substr(comma + 1));
  const auto& names = chain.linkNames();
  if (link == "tool") {  // the tool point, on the last link
    e.payload_link = chain.size() - 1;
    e.payload_mass_max = mass;
    e.payload_com = tool_point;
    return;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == link) {
      e.payload_link = static_cast<int>(i);
      e.payload_mass_max = mass;
      return;
    }
  }
  std::string known;
  for (std::size_t i = 0; i < names.size(); ++i) known += (i ? ", " : "") + gravcomp::printable(names[i]);
  throw UsageError("--payload: '" + gravcomp::printable(link) + "' is not a link of the chain (links: " + known + ", or tool)");
}

// An output file must be writable: checked before the search, so a typo costs nothing and a
// refused file never follows a printed report.
void checkWritable(const gravcomp::cli::CommandLine& options, const std::string& name) {
  if (!options.count(name)) return;
  const std::string& text = options.at(name);
  if (text.empty()) throw UsageError("--" + name + " needs a file name");
  const std::filesystem::path path(text);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw UsageError("--" + name + ": '" + gravcomp::printable(text) + "' is a directory");
  if (name == "plot" && path.extension() != ".png") throw UsageError("--plot writes a PNG: give FILE.png");
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, error))
    throw UsageError("--" + name + ": the directory '" + gravcomp::printable(parent.string()) + "' does not exist");
  if (access(parent.c_str(), W_OK) != 0) throw UsageError("--" + name + ": cannot write in '" + gravcomp::printable(parent.string()) + "'");
  if (std::filesystem::exists(path, error) && access(path.c_str(), W_OK) != 0)
    throw UsageError("--" + name + ": cannot write '" + gravcomp::printable(text) + "'");
}

int run(int argc, char** argv) {
  const auto options = gravcomp::cli::parseOptions(
      argc, argv,
      {"urdf", "tip", "base", "strict", "model", "folded", "tilt-max", "accel-vertical", "accel-horizontal", "payload", "grid", "plot",
       "json", "help"},
      {"strict"}, {"folded"});
  if (options.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  const gravcomp::BaseMotionLimits motion = bounds(options);
  gravcomp::EnvelopeOptions e;
  if (options.count("grid")) {
    const double grid = gravcomp::cli::parseNumbers("grid", options.at("grid"), 1)[0];
    if (grid != std::floor(grid) || grid < 2 || grid > 10000) throw UsageError("--grid is a whole number of points per joint, 2 to 10000");
    e.grid = static_cast<int>(grid);
  }
  checkWritable(options, "json");
  checkWritable(options, "plot");
  if (options.count("json") && options.count("plot") &&
      std::filesystem::absolute(options.at("json")) == std::filesystem::absolute(options.at("plot")))
    throw UsageError("--json and --plot name the same file");
  if (options.count("plot") && !gravcomp::cli::runPythonScript("import matplotlib", {}))
    throw UsageError("--plot needs python3 with matplotlib (Debian: python3-matplotlib)");
  const Model model = loadModel(options);
  gravcomp::Chain<double, gravcomp::Dynamic> chain(model.spec);
  gravcomp::cli::applyFoldedPositions(chain, gravcomp::cli::foldedPositions(options));
  payload(options, chain, model.spec.tool_point, e);
  e.motor_map = model.motor_map;
  const gravcomp::Envelope envelope = gravcomp::actuatorEnvelope(chain, motion, e);

  // The files first, the report last: a failure leaves stdout empty.
  if (options.count("json")) {
    std::ofstream out(options.at("json"));
    out << gravcomp::envelopeJson(chain, motion, e, envelope);
    if (!out) throw UsageError("--json: cannot write '" + gravcomp::printable(options.at("json")) + "'");
  }
  if (options.count("plot") && !gravcomp::envelope::plot(chain, envelope, options.at("plot")))
    throw UsageError("--plot: no PNG written (matplotlib failed, or its temporary file could not be written)");
  for (const std::string& warning : model.spec.warnings) std::cerr << "gravcomp-envelope: warning: " << warning << "\n";
  std::cout << gravcomp::envelopeText(model.label, chain, motion, e, envelope);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-envelope", &run, argc, argv); }
