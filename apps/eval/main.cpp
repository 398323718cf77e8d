// gravcomp-eval: compensation torques for one pose of a robot, as JSON.
//
//   gravcomp-eval (--urdf FILE [--tip LINK] [--base LINK] [--strict] | --model raven-left|raven-right)
//                 [--folded NAME=VALUE,...] --q v1,v2,...
//                 (--gravity gx,gy,gz | --accel fx,fy,fz [--sensor-rpy r,p,y])
//                 [--omega wx,wy,wz --alpha ax,ay,az --sensor-pos x,y,z]   (rotating base)
//   gravcomp-eval (--urdf FILE ... | --model NAME) --describe
//
// Prints {"tau": [...], "joints": [...]}; exit 2 with a one-line message on bad input.

#include <cstdio>
#include <iostream>

#include "command_line.hpp"
#include "gravcomp/describe.hpp"
#include "gravcomp/text.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "urdf_arguments.hpp"

namespace {

using gravcomp::cli::UsageError;

const char* kUsage =
    "usage: gravcomp-eval (--urdf FILE [--tip LINK] [--base LINK] [--strict] | --model raven-left|raven-right)\n"
    "                     [--folded NAME=VALUE,...] --q v1,v2,...\n"
    "                     (--gravity gx,gy,gz | --accel fx,fy,fz [--sensor-rpy r,p,y])\n"
    "       gravcomp-eval (--urdf FILE ... | --model NAME) --describe\n"
    "  --tip, --base  the links the chain ends and starts at (default: the only movable branch, the root)\n"
    "  --strict     refuse unphysical inertias and floating or planar joints anywhere in the file\n"
    "  --folded     positions of movable joints off the chain (rad, m; default 0), repeatable\n"
    "  --describe   print what was read: the chain, folded joints, merged links, masses, warnings\n"
    "  --q          joint positions, base to tip (rad, m)\n"
    "  --gravity    apparent gravity in the base frame (m/s^2; level Earth: 0,0,-9.81)\n"
    "  --accel      accelerometer specific force in the sensor frame (level, at rest: 0,0,9.81)\n"
    "  --sensor-rpy sensor mounting roll,pitch,yaw relative to the base (rad, URDF convention)\n"
    "  --omega, --alpha, --sensor-pos  base angular rate (rad/s), its derivative (rad/s^2) and the\n"
    "               accelerometer's position (m), all in the base frame: the exact rotating-base term\n"
    "prints {\"tau\": [...], \"joints\": [...]}: compensation torques (N m) / forces (N)\n";

gravcomp::ChainSpec loadSpec(const gravcomp::cli::CommandLine& options) {
  if (options.count("urdf") == options.count("model")) throw UsageError("give exactly one of --urdf FILE or --model NAME");
  if (options.count("model")) {
    for (const std::string& name : gravcomp::cli::kUrdfOptionNames)
      if (options.count(name)) throw UsageError("--" + name + " goes with --urdf, not --model");
    const std::string& name = options.at("model");
    if (name == "raven-left") return gravcomp::raven::spec(gravcomp::raven::Arm::Left);
    if (name == "raven-right") return gravcomp::raven::spec(gravcomp::raven::Arm::Right);
    throw UsageError("unknown model '" + name + "' (known: raven-left, raven-right)");
  }
  return gravcomp::specFromUrdfFile(options.at("urdf"), gravcomp::cli::urdfOptions(options));
}

Eigen::Vector3d baseGravity(const gravcomp::cli::CommandLine& options) {
  if (options.count("gravity") == options.count("accel")) throw UsageError("give exactly one of --gravity or --accel");
  if (options.count("gravity")) {
    if (options.count("sensor-rpy")) throw UsageError("--sensor-rpy goes with --accel, not --gravity");
    const auto g = gravcomp::cli::parseNumbers("gravity", options.at("gravity"), 3);
    return Eigen::Vector3d(g[0], g[1], g[2]);
  }
  const auto f = gravcomp::cli::parseNumbers("accel", options.at("accel"), 3);
  Eigen::Matrix3d rotation_base_sensor = Eigen::Matrix3d::Identity();
  if (options.count("sensor-rpy")) {
    const auto rpy = gravcomp::cli::parseNumbers("sensor-rpy", options.at("sensor-rpy"), 3);
    rotation_base_sensor = gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  }
  return gravcomp::apparentGravity<double>(Eigen::Vector3d(f[0], f[1], f[2]), rotation_base_sensor);
}

Eigen::Vector3d vectorOption(const gravcomp::cli::CommandLine& options, const std::string& name) {
  if (!options.count(name)) return Eigen::Vector3d::Zero();
  const auto v = gravcomp::cli::parseNumbers(name, options.at(name), 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// The rotating-base inputs: the specific force is the sensor's, i.e. minus the apparent gravity.
gravcomp::BaseSensorReadings<double> baseMotion(const gravcomp::cli::CommandLine& options,
                                             const Eigen::Vector3d& gravity_base) {
  gravcomp::BaseSensorReadings<double> base;
  base.specific_force = -gravity_base;
  base.sensor_position = vectorOption(options, "sensor-pos");
  base.angular_velocity = vectorOption(options, "omega");
  base.angular_acceleration = vectorOption(options, "alpha");
  return base;
}

void printJson(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, const Eigen::VectorXd& tau) {
  std::printf("{\"tau\": [");
  for (int i = 0; i < chain.size(); ++i) std::printf("%s%.17g", i ? ", " : "", tau[i]);
  std::printf("], \"joints\": [");
  for (int i = 0; i < chain.size(); ++i)
    std::printf("%s%s", i ? ", " : "", gravcomp::jsonString(chain.jointNames()[static_cast<std::size_t>(i)]).c_str());
  std::printf("]}\n");
}

int run(int argc, char** argv) {
  const auto options = gravcomp::cli::parseOptions(
      argc, argv,
      {"urdf", "tip", "base", "strict", "model", "folded", "describe", "q", "gravity", "accel", "sensor-rpy", "omega",
       "alpha", "sensor-pos", "help"},
      {"strict", "describe"}, {"folded"});
  if (options.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  const gravcomp::ChainSpec spec = loadSpec(options);
  gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
  gravcomp::cli::applyFoldedPositions(chain, gravcomp::cli::foldedPositions(options));
  if (options.count("describe")) {
    std::cout << gravcomp::describeChain(spec, chain);
    return 0;
  }
  for (const std::string& warning : spec.warnings) std::cerr << "gravcomp-eval: warning: " << warning << "\n";
  if (!options.count("q")) throw UsageError("--q is required (" + std::to_string(chain.size()) + " joint positions)");
  const auto q_values = gravcomp::cli::parseNumbers("q", options.at("q"));
  if (static_cast<int>(q_values.size()) != chain.size())
    throw UsageError("--q has " + std::to_string(q_values.size()) + " values but the chain has " +
                     std::to_string(chain.size()) + " joints");
  const Eigen::Vector3d gravity = baseGravity(options);
  const bool rotating = options.count("omega") || options.count("alpha") || options.count("sensor-pos");

  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q_values.data(), chain.size());
  for (int i = 0; i < chain.size(); ++i) {
    if (q[i] < chain.lowerLimits()[i] || q[i] > chain.upperLimits()[i])
      std::cerr << "gravcomp-eval: warning: joint '" << gravcomp::printable(chain.jointNames()[static_cast<std::size_t>(i)]) << "' at " << q[i]
                << " is outside its limits [" << chain.lowerLimits()[i] << ", " << chain.upperLimits()[i]
                << "]; computed anyway\n";
  }
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  Eigen::VectorXd tau(chain.size());
  const gravcomp::Status status = rotating
      ? gravcomp::exactCompensation(chain, workspace, q, baseMotion(options, gravity), tau)
      : gravcomp::compensation(chain, workspace, q, gravity, tau);
  if (status != gravcomp::Status::Ok) throw UsageError(std::string("cannot compute: ") + gravcomp::toString(status));
  printJson(chain, tau);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-eval", &run, argc, argv); }
