#include "plant_options.hpp"

#include <algorithm>
#include <cmath>

#include "cable_arguments.hpp"
#include "command_line.hpp"
#include "realtime.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/sensor.hpp"
#include "gravcomp/urdf.hpp"
#include "lcm_common.hpp"
#include "attach_arguments.hpp"
#include "push_argument.hpp"
#include "robot_arguments.hpp"
#include "urdf_arguments.hpp"

namespace gravcomp::plant {
namespace {
using cli::parseNumbers;
using cli::UsageError;
using Options = cli::CommandLine;

const char* kUsage =
    "usage: gravcomp-plant [--urdf FILE] [--tip LINK] [--base LINK] [--strict] [--folded NAME=VALUE,...]\n"
    "       [--lcm-url URL] [--realtime | --lockstep]\n"
    "       [--motion 'SPEC; SPEC...'] [--scenario FILE]   base motions (see base_motion.hpp), default still\n"
    "       [--duration S] [--rate HZ] [--accel-rate HZ] [--accel-noise M/S2] [--accel-range M/S2]\n"
    "       [--gyro-noise RAD/S] [--truth-rate HZ] [--sensor-pos x,y,z] [--sensor-rpy r,p,y] [--seed N]\n"
    "       [--accelerometer ID,WHERE[,X,Y,Z[,R,P,Y]]] (repeatable) one more accelerometer, published with its\n"
    "                                  sensor_id: WHERE is base or a chain link's name, X,Y,Z (m) and R,P,Y (rad)\n"
    "                                  its place in that frame; ID 0 is the base's (--sensor-pos, --sensor-rpy)\n"
    "                                  unless given here\n"
    "       [--rotor-inertia v,...] (RAVEN default 1.3e-5 kg m^2 per motor through its transmission)\n"
    "       [--no-rotors] [--viscous v,...] [--coulomb v,...] [--q0 q,...]\n"
    "       [--max-torque v,...] (commands are clipped to it; default the URDF's effort limits)\n"
    "       [--push T,JOINT,VALUE,DURATION] (repeatable) an external force on a joint (number from 1 or name;\n"
    "                                  N m or N) from T s for DURATION s, on top of the actuators; in the truth\n"
    "                                  channel, never in the joint state's torque\n"
    "       [--preset raven-ii|ideal] what the thesis's robot had that its model lacks: Coulomb friction\n"
    "                                  0.3,0.3,1.5 and viscous 0.02,0.02,0.5 (joint space), accelerometer noise\n"
    "                                  0.02 m/s^2 at 100 Hz, and a model error (seed 1); printed at start; the\n"
    "                                  options above and below override it (give the controller --lowpass-hz 10)\n"
    "       [--model-error SEED|none] [--mass-spread F] (0.1) [--com-offset M] (0.005) this plant's masses x\n"
    "                                  U(1-F,1+F) and COMs moved up to M per axis from the URDF's\n"
    "       [--payload KG] an unmodelled point mass at the tool point (the same as --attach 0,tool,KG)\n"
    "       [--attach T,WHERE,KG[,X,Y,Z]] (repeatable) a tool change: KG kg put on WHERE (a link's name, or\n"
    "                                  tool) at T s, its centre of mass at X,Y,Z m in that link's frame (0,0,0);\n"
    "                                  real mass in Simbody, in the truth channel, never told to the controller\n"
    "       [--detach T,WHERE] (repeatable) what is on WHERE taken off at T s\n"
    "       [--cable-model rigid|elastic] how the rotors drive the joints: exactly, or through cables that\n"
    "                                  stretch (default rigid; elastic with --preset raven-ii on a RAVEN arm)\n"
    "       [--cable-stiffness K,...] [--cable-damping D,...] per motor at the rotor, N m/rad and N m s/rad\n"
    "       [--stiction S,...] [--rotor-coulomb F,...] per motor at the rotor, N m: a rotor at rest stays\n"
    "                                  stuck until the torque holding it exceeds S, then slides against F\n"
    "       [--encoder-counts N] per motor turn: the joint state is T^-1 of the counted rotor angles (0: exact)\n"
    "       [--tool-cables none|JOINT,INERTIA,RATIO,COULOMB,VISCOUS] tool motors' rotors (kg m^2) turning RATIO\n"
    "                                  per unit of JOINT (from 1), and their cables' friction on it\n"
    "       [--accuracy A] [--wait-limit S] (lockstep, default 10; 0 = forever)\n"
    "       [--command-timeout S] (simulated time a command stays valid, default 0.02)\n"
    "       [--on-timeout brake|zero] (without a valid command: lock the joints, as a real arm's brakes, until\n"
    "                                  commands return (default), or apply zero torque)\n"
    "       [--rt [--rt-priority P] [--rt-cpu N]] SCHED_FIFO (80), memory locked, pinned; real time: each\n"
    "                                  tick starts at its absolute deadline (clock_nanosleep)\n"
    "  A command is applied only when it answers a joint state this plant sent (its run id and one of its\n"
    "  recent stamps, none from the future) and has one torque per joint; others are rejected and counted.\n";

double number(const Options& o, const std::string& name, double fallback, bool positive_only) {
  return cli::numberOption(o, name, fallback, positive_only);
}

Eigen::VectorXd list(const Options& o, const std::string& name) {
  if (!o.count(name)) return {};
  const auto v = parseNumbers(name, o.at(name));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<std::string> splitSpecs(const std::string& text) {
  std::vector<std::string> specs;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string spec = text.substr(start, end - start);
    if (spec.find_first_not_of(" \t") != std::string::npos) specs.push_back(spec);
    start = end + 1;
  }
  return specs;
}
// --accelerometer ID,WHERE[,X,Y,Z[,R,P,Y]]: WHERE is "base" or a chain link's name.
PlantAppOptions::Accelerometer accelerometer(const std::string& text, const Chain<double, Dynamic>& chain) {
  const std::size_t first = text.find(','), second = text.find(',', first == std::string::npos ? first : first + 1);
  if (first == std::string::npos) throw UsageError("--accelerometer takes ID,WHERE[,X,Y,Z[,R,P,Y]], got '" + cli::oneLine(text) + "'");
  PlantAppOptions::Accelerometer a;
  const std::vector<double> id = parseNumbers("accelerometer", text.substr(0, first), 1);
  if (!(id[0] >= 0 && id[0] <= 1e9 && id[0] == std::floor(id[0]))) throw UsageError("--accelerometer: the ID is a whole number from 0");
  a.id = static_cast<int>(id[0]);
  const std::string where = text.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
  if (where != "base") {
    const std::vector<std::string>& links = chain.linkNames();
    const auto found = std::find(links.begin(), links.end(), where);
    if (found == links.end()) throw UsageError("--accelerometer: '" + cli::oneLine(where) + "' is neither base nor a link of the chain");
    a.mount.link = static_cast<int>(found - links.begin());
  }
  if (second == std::string::npos) return a;
  const std::vector<double> v = parseNumbers("accelerometer", text.substr(second + 1));
  if (v.size() != 3 && v.size() != 6) throw UsageError("--accelerometer: after WHERE, X,Y,Z or X,Y,Z,R,P,Y");
  a.mount.position = Eigen::Vector3d(v[0], v[1], v[2]);
  if (v.size() == 6) a.mount.rotation = rotationFromRpy(v[3], v[4], v[5]);
  return a;
}

std::vector<PlantAppOptions::Accelerometer> accelerometers(const Options& o, const Chain<double, Dynamic>& chain, const simbody::SensorMount& base) {
  std::vector<PlantAppOptions::Accelerometer> out{{0, base}};
  bool base_given = false;  // an --accelerometer with ID 0 replaces the default base sensor
  for (const std::string& text : o.all("accelerometer")) {
    const PlantAppOptions::Accelerometer a = accelerometer(text, chain);
    const bool taken = a.id == 0 ? base_given : std::any_of(out.begin(), out.end(), [&](const auto& b) { return b.id == a.id; });
    if (taken) throw UsageError("--accelerometer: sensor ID " + std::to_string(a.id) + " is given twice");
    if (a.id == 0) {
      out.front() = a;
      base_given = true;
    } else {
      out.push_back(a);
    }
  }
  return out;
}
}  // namespace

const char* plantUsage() { return kUsage; }

PlantAppOptions parsePlantOptions(int argc, char** argv) {
  const Options o = cli::parseOptions(argc, argv,
      {"urdf", "tip", "base", "strict", "folded", "lcm-url", "realtime", "lockstep", "motion", "scenario", "duration", "rate", "accel-rate",
       "accel-noise", "accel-range", "gyro-noise", "truth-rate", "sensor-pos", "sensor-rpy", "seed", "rotor-inertia",
       "no-rotors", "viscous", "coulomb", "max-torque", "q0", "accuracy", "wait-limit", "command-timeout", "on-timeout", "rt", "rt-priority", "rt-cpu", "push", "help",
       "preset", "model-error", "mass-spread", "com-offset", "payload", "cable-model", "cable-stiffness", "cable-damping", "stiction",
       "rotor-coulomb", "encoder-counts", "tool-cables", "accelerometer", "attach", "detach"},
      {"realtime", "lockstep", "no-rotors", "strict", "rt"}, {"folded", "push", "accelerometer", "attach", "detach"});
  PlantAppOptions out;
  if (o.count("help")) {
    out.help = true;
    return out;
  }
  out.urdf = o.count("urdf") ? o.at("urdf") : GRAVCOMP_DEFAULT_URDF;
  out.lcm_url = o.count("lcm-url") ? o.at("lcm-url") : apps::DEFAULT_LCM_URL;
  if (o.count("realtime") && o.count("lockstep")) throw UsageError("give one of --realtime or --lockstep");
  out.lockstep = o.count("lockstep") > 0;
  out.motion = simbody::parseMotions(splitSpecs(o.count("motion") ? o.at("motion") : "still"));
  if (o.count("scenario")) out.motion += simbody::loadScenario(o.at("scenario"));
  out.duration = number(o, "duration", 0.0, false);
  out.rate = number(o, "rate", 1000.0, true);
  const UrdfOptions urdf_options = cli::urdfOptions(o);
  out.robot = cli::simulatedRobot(o, out.urdf, urdf_options);
  const simbody::RobotPreset& preset = out.robot.preset;
  out.accel_rate = number(o, "accel-rate", preset.accel_rate, true);
  out.accel_noise = number(o, "accel-noise", preset.accel_noise, false);
  out.accel_range = number(o, "accel-range", 2.0 * kStandardGravity, true);
  out.gyro_noise = number(o, "gyro-noise", 0.0, false);
  out.truth_rate = number(o, "truth-rate", 100.0, true);
  out.wait_limit = number(o, "wait-limit", 10.0, false);
  out.command_timeout = number(o, "command-timeout", 0.02, true);
  out.rt = cli::realtimeRequest(o);
  const std::string on_timeout = o.count("on-timeout") ? o.at("on-timeout") : "brake";
  if (on_timeout != "brake" && on_timeout != "zero") throw cli::UsageError("--on-timeout takes brake or zero, got '" + on_timeout + "'");
  out.brake_on_timeout = on_timeout == "brake";
  out.seed = static_cast<unsigned>(number(o, "seed", 1.0, false));
  if (o.count("sensor-pos")) {
    const auto v = parseNumbers("sensor-pos", o.at("sensor-pos"), 3);
    out.sensor.position = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (o.count("sensor-rpy")) {
    const auto v = parseNumbers("sensor-rpy", o.at("sensor-rpy"), 3);
    out.sensor.rotation = rotationFromRpy(v[0], v[1], v[2]);
  }
  out.plant.tip = urdf_options.tip;
  out.plant.base = urdf_options.base;
  out.plant.strict = urdf_options.strict;
  out.plant.folded = cli::foldedPositions(o);
  out.plant.viscous = o.count("viscous") ? list(o, "viscous") : preset.viscous;
  out.plant.coulomb = o.count("coulomb") ? list(o, "coulomb") : preset.coulomb;
  out.plant.max_torque = list(o, "max-torque");
  out.plant.accuracy = number(o, "accuracy", 1e-6, true);
  out.q0 = list(o, "q0");
  // The values in force, for the lines printed at start.
  out.robot.preset.coulomb = out.plant.coulomb;
  out.robot.preset.viscous = out.plant.viscous;
  out.robot.preset.accel_noise = out.accel_noise;
  out.robot.preset.accel_rate = out.accel_rate;
  // The same rule as the controller's: a RAVEN arm is a 3-joint chain whose root is raven_*.
  const ChainSpec spec = specFromUrdfFile(out.urdf, urdf_options);
  Chain<double, Dynamic> chain(spec);
  cli::applyFoldedPositions(chain, out.plant.folded);  // refuses names that are not folded joints here
  out.raven = raven::isRavenArm(chain);
  for (const std::string& text : o.all("push")) out.pushes.push_back(cli::parsePush(text, chain.jointNames()));
  out.plant.attachments = cli::parseAttachments(o);
  out.accelerometers = accelerometers(o, chain, out.sensor);
  out.zero_pose = Eigen::VectorXd::Zero(chain.size()).cwiseMax(chain.lowerLimits()).cwiseMin(chain.upperLimits());
  // Rotor inertia: RAVEN arms by default through their coupled transmission; another robot
  // through an identity transmission when --rotor-inertia is given.
  const bool raven = out.raven;
  if (!o.count("no-rotors")) {
    Eigen::VectorXd inertia = list(o, "rotor-inertia");
    if (raven) {
      if (inertia.size() == 0) inertia = Eigen::Vector3d::Constant(1.3e-5);
      out.plant.transmission = raven::motorTransmission();
    } else if (inertia.size()) {
      out.plant.transmission = Eigen::MatrixXd::Identity(inertia.size(), inertia.size());
    }
    out.plant.rotor_inertia = inertia;
  }
  cli::applyCableOptions(o, chain.size(), raven, out.robot.preset, out.plant);
  out.robot.preset.coulomb = out.plant.coulomb;
  return out;
}

}  // namespace gravcomp::plant
