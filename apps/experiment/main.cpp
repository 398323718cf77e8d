// gravcomp-experiment: one closed-loop run of a simulated robot and the controller in one process
// (simbody::ClosedLoop), as fast as Simbody integrates, with the thesis's metrics as JSON. The
// robot may differ from the controller's model (--preset, --model-error, --payload); the base
// moves as gravcomp-plant's does; the target is a hold, the thesis's Cartesian path, a sweep of
// poses held in turn, or a step. scripts/experiments.sh runs the thesis's experiments with it.

#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cable_arguments.hpp"
#include "command_line.hpp"
#include "gravcomp/control/controller.hpp"
#include "gravcomp/control/raven_gains.hpp"
#include "gravcomp/control/run_metrics.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/simbody/closed_loop.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"
#include "json_out.hpp"
#include "observers.hpp"
#include "attach_arguments.hpp"
#include "push_argument.hpp"
#include "robot_arguments.hpp"
#include "urdf_arguments.hpp"

namespace {

using namespace gravcomp;
using cli::UsageError;

std::string jsonNumberText(double v) { return experiment::jsonNumber(v); }

const char* kUsage =
    "usage: gravcomp-experiment [--model raven-left|raven-right | --urdf FILE [--tip LINK] [--base LINK]]\n"
    "         [--controller-urdf FILE]   the controller's model (default: the robot's nominal URDF)\n"
    "         [--preset raven-ii|ideal] [--model-error SEED|none] [--mass-spread F] [--com-offset M] [--payload KG]\n"
    "         [--attach T,WHERE,KG[,X,Y,Z]] [--detach T,WHERE] (repeatable) tool changes, as gravcomp-plant's\n"
    "         [--coulomb v,..] [--viscous v,..] [--accel-noise M/S2] [--accel-rate HZ] [--lowpass-hz HZ] [--rate HZ]\n"
    "         [--rotor-scale F [--match-bandwidth]]  rotor inertia x F (RAVEN-I-like: 0.05), gains scaled so each\n"
    "                                                joint keeps its bandwidth\n"
    "         [--cable-model rigid|elastic] [--cable-stiffness K,..] [--cable-damping D,..] [--stiction S,..]\n"
    "         [--rotor-coulomb F,..] [--encoder-counts N] [--tool-cables none|JOINT,INERTIA,RATIO,COULOMB,VISCOUS]\n"
    "                                                the cables, as gravcomp-plant takes them (elastic with\n"
    "                                                --preset raven-ii on a RAVEN arm)\n"
    "         [--joint-estimate motor|elastic] [--controller-cable-stiffness K,..] [--gravity-at measured|desired]\n"
    "                                                the controller's view of the joints (elastic: the links\n"
    "                                                estimated from the motors, with the plant's stiffness x\n"
    "                                                U(0.8, 1.2) from the model-error seed unless given)\n"
    "         [--motion 'SPEC; SPEC'] [--mode pd|pd+sg|pd+dg|dg|sg|pd+exact]\n"
    "         [--target hold|cartesian|poses|step] [--home q,..] [--amplitude M] [--period S] [--cycles N]\n"
    "         poses: --poses 'q,..;q,..' [--move-time S] (1) [--hold-time S] (2.5) [--window S] (1): the last\n"
    "                window of each hold is averaged\n"
    "         step:  --step q,.. [--step-time S] (1)\n"
    "         [--push T,JOINT,VALUE,DURATION] [--drift-window S] (2) [--rest-speed V] (0.005)\n"
    "         [--brake-until S]  the joints are held (the plant's brakes: a hand holding the arm) until then\n"
    "         [--accuracy A] (the integrator's, 1e-6) [--integrator rk-merson|rk3] [--duration S] (needed for hold and step; at most 1e5)\n"
    "         [--settle S] [--name TEXT] [--json FILE] [--trace FILE] [--trace-rate HZ] (100) [--strict] [--folded NAME=VALUE,..]\n"
    "         [--link-accelerometers]  an accelerometer on each revolute joint's link: the joint angles they give\n"
    "                                  against the truth, rms_accel_link_error in the JSON (not fed to the controller)\n";

// A number option within [low, high] (positive or not as numberOption takes it).
double within(const cli::CommandLine& o, const std::string& name, double fallback, double low, double high) {
  const double v = cli::numberOption(o, name, fallback, low > 0);
  if (v < low || v > high) throw UsageError("--" + name + " must be from " + jsonNumberText(low) + " to " + jsonNumberText(high));
  return v;
}

// Options that only mean something with one target (or another option): given otherwise, a usage
// error rather than silently ignored.
void onlyWith(const cli::CommandLine& o, const std::vector<std::string>& names, bool allowed, const std::string& needs) {
  for (const std::string& name : names)
    if (o.count(name) && !allowed) throw UsageError("--" + name + " needs " + needs);
}

Eigen::VectorXd numbers(const cli::CommandLine& o, const std::string& name, int count = 0) {
  const auto v = cli::parseNumbers(name, o.at(name), static_cast<std::size_t>(count));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    const std::string part = text.substr(start, end - start);
    if (part.find_first_not_of(" \t") != std::string::npos) parts.push_back(part);
    start = end + 1;
  }
  return parts;
}

std::string modelPath(const cli::CommandLine& o) {
  if (o.count("model") && o.count("urdf")) throw UsageError("give one of --model or --urdf");
  if (o.count("urdf")) return o.at("urdf");
  const std::string model = o.count("model") ? o.at("model") : "raven-left";
  if (model == "raven-left") return GRAVCOMP_URDF_DIR "/raven_left.urdf";
  if (model == "raven-right") return GRAVCOMP_URDF_DIR "/raven_right.urdf";
  throw UsageError("unknown model '" + model + "' (raven-left, raven-right)");
}

// Each joint's effective inertia at q (the diagonal of the inverse of M^-1 with the rotors): the
// acceleration from rest under the hold torque plus a small extra torque, one joint at a time.
Eigen::VectorXd effectiveInertia(const simbody::UrdfDocument& urdf, const simbody::PlantOptions& options, const Eigen::VectorXd& q) {
  simbody::PlantOptions bare = options;
  bare.coulomb.resize(0);
  bare.viscous.resize(0);
  bare.max_torque = Eigen::VectorXd::Constant(q.size(), 1e9);
  simbody::SimbodyPlant plant(urdf, simbody::parseMotion("still"), bare);
  simbody::HarnessOptions h;
  static_cast<simbody::ChainChoice&>(h) = options;
  simbody::SimbodyArm arm(urdf, simbody::parseMotion("still"), h);
  const Eigen::VectorXd hold = arm.holdTorque(0.0, q);
  Eigen::VectorXd inertia(q.size());
  const double dt = 1e-4;
  for (int i = 0; i < q.size(); ++i) {
    plant.reset(0.0, q, Eigen::VectorXd::Zero(q.size()));
    Eigen::VectorXd command = hold;
    const double extra = 1e-3;
    command[i] += extra;
    plant.step(command, dt);
    inertia[i] = extra * dt / plant.velocities()[i];
  }
  return inertia;
}

struct Setup {
  std::string name, nominal_path;
  cli::SimulatedRobot robot;
  simbody::PlantOptions plant;
  simbody::BaseTrajectory motion;
  control::ControllerConfig config;
  std::shared_ptr<Chain<double, Dynamic>> chain;
  simbody::ClosedLoopOptions loop;
  std::string target_kind = "hold";
  std::vector<std::pair<double, double>> windows;
  double duration = 0.0, settle = 0.0, drift_window = 2.0, rest_speed = 0.005, step_time = 1.0, trace_rate = 100.0;
  bool link_accelerometers = false;  ///< --link-accelerometers: the third view of the joints, in the JSON
  double rotor_scale = 1.0, brake_until = 0.0;
  Eigen::VectorXd step_to, gain_scale;
  std::string json_path, trace_path;
};

// Pose sweep: from home to each pose in move_time (linear), then hold; window = the hold's end.
void poseWaypoints(const cli::CommandLine& o, Setup& s) {
  const int n = s.chain->size();
  const double move = within(o, "move-time", 1.0, 1e-3, 3600), hold = within(o, "hold-time", 2.5, 1e-3, 3600);
  const double window = within(o, "window", 1.0, 1e-3, 3600);
  if (window > hold) throw UsageError("--window must not exceed --hold-time");
  if (!o.count("poses")) throw UsageError("--target poses needs --poses 'q,..;q,..'");
  auto& t = s.config.target;
  t.kind = control::TargetConfig::Kind::JointWaypoints;
  Eigen::VectorXd row(n + 1);
  row << 0.0, t.home;
  t.waypoints.push_back(row);
  double clock = 0.0;
  const std::vector<std::string> pose_texts = split(o.at("poses"), ';');
  if (pose_texts.empty() || pose_texts.size() > 1000) throw UsageError("--poses takes 1 to 1000 poses");
  for (const std::string& text : pose_texts) {
    const auto v = cli::parseNumbers("poses", text, static_cast<std::size_t>(n));
    const Eigen::VectorXd pose = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
    clock += move;
    row << clock, pose;
    t.waypoints.push_back(row);
    clock += hold;
    row << clock, pose;
    t.waypoints.push_back(row);
    s.windows.emplace_back(clock - window, clock);
  }
  if (s.duration <= 0) s.duration = clock;
  if (s.duration < clock) throw UsageError("--duration is shorter than the pose sweep (" + jsonNumberText(clock) + " s)");
}

// The command line, every option this program knows; --help prints the usage and exits.
cli::CommandLine commandLine(int argc, char** argv) {
  std::vector<std::string> known = {"model", "urdf", "controller-urdf", "coulomb", "viscous", "accel-noise", "accel-rate", "lowpass-hz", "rate",
                                    "rotor-scale", "match-bandwidth", "motion", "mode", "target", "home", "amplitude", "period", "cycles",
                                    "poses", "move-time", "hold-time", "window", "step", "step-time", "push", "drift-window", "rest-speed",
                                    "duration", "settle", "accuracy", "integrator", "brake-until", "name", "json", "trace", "trace-rate", "folded", "link-accelerometers", "help"};
  known.insert(known.end(), cli::kUrdfOptionNames.begin(), cli::kUrdfOptionNames.end());
  known.insert(known.end(), cli::kRobotOptionNames.begin(), cli::kRobotOptionNames.end());
  known.insert(known.end(), cli::kCableOptionNames.begin(), cli::kCableOptionNames.end());
  known.insert(known.end(), {"joint-estimate", "gravity-at", "controller-cable-stiffness", "attach", "detach"});
  const cli::CommandLine o = cli::parseOptions(argc, argv, known, {"strict", "match-bandwidth", "link-accelerometers"}, {"push", "folded", "attach", "detach"});
  if (o.count("help")) {
    std::cout << kUsage;
    std::exit(0);
  }
  return o;
}

// The simulated robot and its plant: model, friction, integrator, rotors, base motion, loop rates, pushes.
void parsePlant(const cli::CommandLine& o, Setup& s) {
  s.nominal_path = modelPath(o);
  const UrdfOptions urdf_options = cli::urdfOptions(o);
  s.robot = cli::simulatedRobot(o, s.nominal_path, urdf_options);
  s.name = o.count("name") ? o.at("name") : "run";
  if (s.name.find_first_of("\n\r") != std::string::npos) throw UsageError("--name must be one line");
  s.chain = std::make_shared<Chain<double, Dynamic>>(
      loadUrdf<double, Dynamic>(o.count("controller-urdf") ? o.at("controller-urdf") : s.nominal_path, urdf_options));
  cli::applyFoldedPositions(*s.chain, cli::foldedPositions(o));
  const int n = s.chain->size();
  const bool raven = raven::isRavenArm(*s.chain);
  simbody::RobotPreset& preset = s.robot.preset;
  s.plant.tip = urdf_options.tip;
  s.plant.base = urdf_options.base;
  s.plant.strict = urdf_options.strict;
  s.plant.folded = cli::foldedPositions(o);
  s.plant.coulomb = o.count("coulomb") ? numbers(o, "coulomb", n) : preset.coulomb;
  s.plant.viscous = o.count("viscous") ? numbers(o, "viscous", n) : preset.viscous;
  preset.coulomb = s.plant.coulomb;
  preset.viscous = s.plant.viscous;
  s.plant.accuracy = within(o, "accuracy", 1e-6, 1e-12, 0.1);
  const std::string integrator = o.count("integrator") ? o.at("integrator") : "rk-merson";
  if (integrator == "rk3") s.plant.integrator = simbody::PlantOptions::Integrator::RungeKutta3;
  else if (integrator != "rk-merson") throw UsageError("unknown integrator '" + integrator + "' (rk-merson, rk3)");
  s.rotor_scale = within(o, "rotor-scale", 1.0, 1e-3, 1e3);
  onlyWith(o, {"rotor-scale"}, raven, "a RAVEN arm (its rotors sit behind its transmission)");
  onlyWith(o, {"match-bandwidth"}, o.count("rotor-scale") > 0, "--rotor-scale");
  if (raven) {
    s.plant.transmission = raven::motorTransmission();
    s.plant.rotor_inertia = Eigen::Vector3d::Constant(1.3e-5 * s.rotor_scale);
  }
  cli::applyCableOptions(o, n, raven, preset, s.plant);
  preset.coulomb = s.plant.coulomb;
  s.motion = simbody::parseMotions(split(o.count("motion") ? o.at("motion") : "still", ';'));
  s.loop.rate = within(o, "rate", 1000.0, 10.0, 100000.0);
  s.loop.sensors.accel_rate = within(o, "accel-rate", preset.accel_rate, 0.1, s.loop.rate);
  // The reading comes every whole number of ticks: say the rate that gives.
  preset.accel_rate = s.loop.rate / std::max(1.0, std::round(s.loop.rate / s.loop.sensors.accel_rate));
  s.loop.sensors.accel_noise = preset.accel_noise = cli::numberOption(o, "accel-noise", preset.accel_noise, false);
  for (const std::string& text : o.all("push")) s.loop.pushes.push_back(cli::parsePush(text, s.chain->jointNames()));
  s.plant.attachments = cli::parseAttachments(o);
}

// Per motor, U(1 - spread, 1 + spread) from `seed` (a 64-bit LCG, as the model error's masses):
// the same seed gives the same factors everywhere.
Eigen::VectorXd spreadFactors(unsigned seed, Eigen::Index count, double spread) {
  std::uint64_t x = 0x9e3779b97f4a7c15ULL ^ seed;
  Eigen::VectorXd out(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    out[k] = 1.0 + spread * (2.0 * static_cast<double>(x >> 11) * 0x1.0p-53 - 1.0);
  }
  return out;
}

// Where the controller thinks the joints are (--joint-estimate, --gravity-at) and the cable
// stiffness it believes: --controller-cable-stiffness, else the plant's, off by U(0.8, 1.2) per
// motor when the plant has a model error (its seed), as the masses are.
void parseJointEstimate(const cli::CommandLine& o, Setup& s) {
  control::ControllerConfig& c = s.config;
  const int n = s.chain->size();
  const std::string estimate = o.count("joint-estimate") ? o.at("joint-estimate") : "motor";
  if (estimate == "elastic") c.joint_estimate = control::ControllerConfig::JointEstimate::Elastic;
  else if (estimate != "motor") throw UsageError("--joint-estimate takes motor or elastic, got '" + estimate + "'");
  const std::string at = o.count("gravity-at") ? o.at("gravity-at") : "measured";
  if (at == "desired") c.gravity_at = control::ControllerConfig::GravityAt::Desired;
  else if (at != "measured") throw UsageError("--gravity-at takes measured or desired, got '" + at + "'");
  onlyWith(o, {"controller-cable-stiffness"}, c.joint_estimate == control::ControllerConfig::JointEstimate::Elastic, "--joint-estimate elastic");
  if (c.joint_estimate != control::ControllerConfig::JointEstimate::Elastic) return;
  if (c.transmission.size() == 0) c.transmission = s.plant.transmission.size() ? s.plant.transmission : Eigen::MatrixXd::Identity(n, n);
  if (o.count("controller-cable-stiffness")) {
    c.cable_stiffness = numbers(o, "controller-cable-stiffness", static_cast<int>(c.transmission.rows()));
    if (!c.cable_stiffness.allFinite() || (c.cable_stiffness.array() <= 0).any()) throw UsageError("--controller-cable-stiffness takes positive values");
    return;
  }
  if (s.plant.cable_stiffness.size() == c.transmission.rows()) c.cable_stiffness = s.plant.cable_stiffness;
  else if (raven::isRavenArm(*s.chain)) c.cable_stiffness = raven::cableStiffness();
  else throw UsageError("--joint-estimate elastic needs elastic cables in the plant or --controller-cable-stiffness");
  const simbody::RobotPreset& preset = s.robot.preset;
  if (preset.model_error) c.cable_stiffness = c.cable_stiffness.cwiseProduct(spreadFactors(preset.perturbation.seed, c.cable_stiffness.size(), 0.2));
}

// The controller: mode, gains, transmission, filter, home.
void parseController(const cli::CommandLine& o, Setup& s) {
  const int n = s.chain->size();
  const bool raven = raven::isRavenArm(*s.chain);
  simbody::RobotPreset& preset = s.robot.preset;
  control::ControllerConfig& c = s.config;
  const std::string mode = o.count("mode") ? o.at("mode") : "pd+dg";
  if (!control::parseMode(mode, c.mode)) throw UsageError("unknown mode '" + mode + "' (" + control::kModeNames + ")");
  if (raven) {
    control::ravenJointGains(c.kp, c.kd);
  } else {
    c.kp = Eigen::MatrixXd::Identity(n, n) * 100.0;
    c.kd = Eigen::MatrixXd::Identity(n, n) * 5.0;
  }
  if (raven) c.transmission = raven::motorTransmission();
  parseJointEstimate(o, s);
  c.accel.lowpass_hz = preset.controller_lowpass_hz = within(o, "lowpass-hz", preset.controller_lowpass_hz, 0.0, 1e4);
  c.target.home = o.count("home") ? numbers(o, "home", n) : (raven ? Eigen::VectorXd(raven::home()) : Eigen::VectorXd::Zero(n));
}

// Step target: home until --step-time, then the step's joint positions.
void stepWaypoints(const cli::CommandLine& o, Setup& s) {
  const int n = s.chain->size();
  control::ControllerConfig& c = s.config;
  if (!o.count("step")) throw UsageError("--target step needs --step q,..");
  s.step_to = numbers(o, "step", n);
  s.step_time = within(o, "step-time", 1.0, 1e-3, 1e5);
  c.target.kind = control::TargetConfig::Kind::JointWaypoints;
  Eigen::VectorXd row(n + 1);
  for (double t : {0.0, s.step_time}) {
    row << t, c.target.home;
    c.target.waypoints.push_back(row);
  }
  row << s.step_time + 1e-3, s.step_to;
  c.target.waypoints.push_back(row);
  row << 1e6, s.step_to;
  c.target.waypoints.push_back(row);
}

// The target and the run's length: hold, cartesian, poses or step.
void parseTarget(const cli::CommandLine& o, Setup& s) {
  control::ControllerConfig& c = s.config;
  s.duration = within(o, "duration", 0.0, 0.0, 1e5);
  s.settle = within(o, "settle", 0.0, 0.0, 1e5);
  s.target_kind = o.count("target") ? o.at("target") : "hold";
  onlyWith(o, {"amplitude", "period", "cycles"}, s.target_kind == "cartesian", "--target cartesian");
  onlyWith(o, {"poses", "move-time", "hold-time", "window"}, s.target_kind == "poses", "--target poses");
  onlyWith(o, {"step", "step-time"}, s.target_kind == "step", "--target step");
  onlyWith(o, {"drift-window", "rest-speed"}, o.count("push") > 0, "--push");
  if (s.target_kind == "hold") {
    c.target.kind = control::TargetConfig::Kind::Hold;
  } else if (s.target_kind == "cartesian") {
    c.target.kind = control::TargetConfig::Kind::Cartesian;
    c.target.amplitude = within(o, "amplitude", 0.078, 1e-6, 1.0);
    c.target.period = within(o, "period", 4.0, 0.01, 3600);
    const double cycles = within(o, "cycles", 2.0, 1, 1000);
    if (cycles != std::floor(cycles)) throw UsageError("--cycles must be a whole number from 1 to 1000");
    c.target.cycles = static_cast<int>(cycles);
    if (s.duration <= 0) s.duration = 3 * c.target.cycles * c.target.period + 0.5;
  } else if (s.target_kind == "poses") {
    poseWaypoints(o, s);
  } else if (s.target_kind == "step") {
    stepWaypoints(o, s);
  } else {
    throw UsageError("unknown target '" + s.target_kind + "' (hold, cartesian, poses, step)");
  }
  if (!(s.duration > 0)) throw UsageError("--duration must be given and positive for this target");
  if (s.duration * s.loop.rate > 1e9) throw UsageError("--duration x --rate must be at most 1e9 ticks");
}

// --match-bandwidth: gains scaled so that scaled rotors keep the full rotors' bandwidth.
void matchBandwidth(const cli::CommandLine& o, Setup& s) {
  control::ControllerConfig& c = s.config;
  if (s.rotor_scale != 1.0 && o.count("match-bandwidth")) {
    if (!raven::isRavenArm(*s.chain)) throw UsageError("--match-bandwidth needs a RAVEN arm (rotors through its transmission)");
    simbody::PlantOptions full = s.plant;
    full.rotor_inertia = Eigen::Vector3d::Constant(1.3e-5);
    const Eigen::VectorXd ratio = effectiveInertia(s.robot.document, s.plant, c.target.home).cwiseQuotient(
        effectiveInertia(s.robot.document, full, c.target.home));
    if (!ratio.allFinite() || (ratio.array() <= 0).any()) throw UsageError("--match-bandwidth: the effective inertias could not be measured at home");
    s.gain_scale = ratio;
    const Eigen::MatrixXd root = ratio.cwiseSqrt().asDiagonal();
    c.kp = root * c.kp * root;
    c.kd = root * c.kd * root;
  }
}

// What the run records and where: the checks after a push, brakes, trace and JSON files.
void parseRecording(const cli::CommandLine& o, Setup& s) {
  s.drift_window = within(o, "drift-window", 2.0, 1e-3, 1e5);
  s.brake_until = within(o, "brake-until", 0.0, 0.0, 1e5);
  s.rest_speed = within(o, "rest-speed", 0.005, 1e-9, 1e3);
  s.trace_rate = within(o, "trace-rate", 100.0, 0.01, s.loop.rate);
  double push_end = 0.0;
  for (const simbody::JointPush& p : s.loop.pushes) push_end = std::max(push_end, p.start + p.duration);
  if (!s.loop.pushes.empty() && s.duration < push_end + 0.25 + s.drift_window)
    throw UsageError("--duration must cover the push, 0.25 s and the drift window (" + jsonNumberText(push_end + 0.25 + s.drift_window) + " s)");
  if (o.count("json")) s.json_path = o.at("json");
  if (o.count("trace")) s.trace_path = o.at("trace");
  s.link_accelerometers = o.count("link-accelerometers") > 0;
  if (!s.json_path.empty() && !std::ofstream(s.json_path)) throw UsageError("cannot write '" + s.json_path + "'");
}

Setup parse(int argc, char** argv) {
  const cli::CommandLine o = commandLine(argc, argv);
  Setup s;
  parsePlant(o, s);
  parseController(o, s);
  parseTarget(o, s);
  matchBandwidth(o, s);
  parseRecording(o, s);
  return s;
}

// What the run records besides the controller's metrics: the holds of the pose windows, the drift
// after a push, the step response, and the trace file.
struct Observers {
  experiment::PoseWindows windows;
  experiment::DriftCheck drift;
  experiment::StepCheck step;
  experiment::LinkTruth links;
  std::optional<experiment::AccelerometerEstimate> accelerometers;
  std::ofstream trace;
  long trace_every = 1;

  explicit Observers(const Setup& s) : drift(driftCheck(s)), step(stepCheck(s)), links(*s.chain, s.settle) {
    if (s.link_accelerometers)
      accelerometers.emplace(*s.chain, s.settle, s.loop.rate, s.loop.sensors.accel_noise, s.config.accel.lowpass_hz, s.robot.preset.perturbation.seed);
    const int n = s.chain->size();
    for (const auto& [start, end] : s.windows) windows.addWindow(start, end, n);
    trace_every = std::max(1L, std::lround(s.loop.rate / s.trace_rate));
    if (s.trace_path.empty()) return;
    trace.open(s.trace_path);
    if (!trace) throw UsageError("cannot write '" + s.trace_path + "'");
    trace << "t";
    for (const char* what : {"q", "target", "torque", "pd", "sg", "dg", "exact"})
      for (int i = 1; i <= n; ++i) trace << "," << what << i;
    trace << ",tool_error,gx,gy,gz\n";
  }

 private:
  static experiment::DriftCheck driftCheck(const Setup& s) {
    std::vector<bool> revolute;
    for (int i = 0; i < s.chain->size(); ++i) revolute.push_back(s.chain->jointType(i) == JointType::Revolute);
    double push_start = 0.0, push_end = 0.0;
    for (const simbody::JointPush& p : s.loop.pushes) {
      push_start = push_end == 0.0 ? p.start : std::min(push_start, p.start);
      push_end = std::max(push_end, p.start + p.duration);
    }
    return experiment::DriftCheck(push_start, push_end, s.loop.pushes.empty() ? 0.0 : s.drift_window, s.rest_speed, revolute);
  }
  static experiment::StepCheck stepCheck(const Setup& s) {
    // Without --step: empty vectors, a check that is not enabled.
    const Eigen::VectorXd step_from = s.step_to.size() ? s.config.target.home : Eigen::VectorXd();
    return experiment::StepCheck(s.step_time, step_from, s.step_to);
  }
};

// The plant, the controller and the loop between them, with the truth the pose windows compare with.
struct Simulation {
  simbody::SimbodyPlant plant;
  simbody::SimbodyArm truth;
  control::Controller controller;
  simbody::ClosedLoop loop;
  control::RunMetrics metrics;

  explicit Simulation(const Setup& s)
      : plant(s.robot.document, s.motion, s.plant),
        truth(s.robot.document, s.motion, truthOptions(s.plant)),
        controller(*s.chain, s.config),
        loop(atHome(plant, s), controller, s.loop),
        metrics(s.chain->size(), s.settle, s.config.transmission) {}

 private:
  // The plant at the target's home, at rest (before the loop checks the two against each other, as
  // it always did: a mismatched home is reported first).
  static simbody::SimbodyPlant& atHome(simbody::SimbodyPlant& plant, const Setup& s) {
    plant.reset(0.0, s.config.target.home, Eigen::VectorXd::Zero(s.chain->size()));
    return plant;
  }
  static simbody::HarnessOptions truthOptions(const simbody::PlantOptions& plant) {
    simbody::HarnessOptions options;
    static_cast<simbody::ChainChoice&>(options) = plant;
    return options;
  }
};

// Runs the loop for the run's duration, feeding every answered tick to the metrics and the
// observers; returns the wall-clock seconds it took.
double simulate(const Setup& s, Simulation& sim, Observers& observers) {
  const int n = s.chain->size();
  simbody::SimbodyPlant& plant = sim.plant;
  Eigen::VectorXd hold;
  const auto started = std::chrono::steady_clock::now();
  const long hold_every = std::max(1L, std::lround(s.loop.rate / 100.0));
  while (plant.time() < s.duration - 0.5 / s.loop.rate) {
    const double t = plant.time();
    if (plant.brakesEngaged() != (t < s.brake_until)) plant.setBrakes(t < s.brake_until);
    const control::TickVerdict verdict = sim.loop.step();
    if (!control::commands(verdict)) continue;
    const control::Output& out = sim.controller.output();
    sim.metrics.add(out);
    const Eigen::VectorXd& q = plant.positions();
    if (observers.windows.wants(t) && sim.loop.ticks() % hold_every == 0) {
      hold = sim.truth.holdTorque(t, q) + plant.attachedHoldTorque();
      observers.windows.add(t, out, q, hold);
    }
    observers.drift.add(plant.time(), q, plant.velocities());
    observers.step.add(plant.time(), q);
    observers.links.add(t, out, q);
    if (observers.accelerometers) observers.accelerometers->add(t, plant, plant.sensedPositions());
    if (observers.trace.is_open() && sim.loop.ticks() % observers.trace_every == 0) {
      std::ofstream& trace = observers.trace;
      trace << t;
      for (const Eigen::VectorXd* v : {&q, &out.target, &out.torque, &out.pd, &out.sg, &out.dg, &out.exact})
        for (int i = 0; i < n; ++i) trace << "," << (*v)[i];
      trace << "," << (out.tool_target - out.tool_position).norm() << "," << out.gravity.x() << "," << out.gravity.y() << "," << out.gravity.z() << "\n";
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// The pose windows, the drift and the step response, as JSON fields.
void addObserverResults(const Setup& s, const Observers& observers, experiment::JsonObject& json) {
  if (!observers.windows.windows().empty()) {
    std::string poses = "[";
    for (const experiment::PoseWindow& w : observers.windows.windows()) {
      experiment::JsonObject p;
      p.add("start", w.start).add("end", w.end).add("q", w.q).add("pd", w.pd).add("sg", w.sg).add("dg", w.dg).add("exact", w.exact);
      p.add("torque", w.torque).add("hold", w.hold).add("samples", static_cast<double>(w.samples));
      poses += (poses.size() > 1 ? ", " : "") + p.str();
    }
    json.raw("poses", poses + "]");
  }
  if (observers.drift.enabled()) {
    const experiment::DriftResult& d = observers.drift.result();
    experiment::JsonObject j;
    j.add("came_to_rest", d.came_to_rest).add("rest_time", d.rest_time).add("drift_deg", d.drift_deg).add("drift_m", d.drift_m);
    j.add("moved_by_push_deg", d.moved_by_push_deg).add("window", s.drift_window);
    json.raw("drift", j.str());
  }
  if (observers.step.enabled()) {
    const experiment::StepResult r = observers.step.result();
    json.raw("step", experiment::JsonObject().add("overshoot", r.overshoot).add("settling", r.settling).str());
  }
}

// The run's result: one JSON object.
std::string resultJson(const Setup& s, const Simulation& sim, const Observers& observers, double wall) {
  const control::RunMetrics& metrics = sim.metrics;
  experiment::JsonObject json;
  json.add("name", s.name).add("mode", control::modeName(s.config.mode)).add("target", s.target_kind).add("motion", s.motion.description);
  std::string lines = "[";
  for (const std::string& line : cli::describe(s.robot, s.plant.transmission)) lines += (lines.size() > 1 ? ", " : "") + experiment::jsonString(line);
  json.raw("robot", lines + "]");
  json.add("cable_model", s.plant.cable_model == simbody::PlantOptions::CableModel::Elastic ? "elastic" : "rigid");
  json.add("joint_estimate", s.config.joint_estimate == control::ControllerConfig::JointEstimate::Elastic ? "elastic" : "motor");
  json.add("gravity_at", s.config.gravity_at == control::ControllerConfig::GravityAt::Desired ? "desired" : "measured");
  if (s.config.cable_stiffness.size()) json.add("controller_cable_stiffness", s.config.cable_stiffness);
  json.add("sim_seconds", sim.plant.time()).add("wall_seconds", wall).add("ticks", static_cast<double>(sim.loop.ticks()));
  json.add("unanswered", static_cast<double>(sim.loop.unanswered())).add("settle", s.settle);
  // The tool's error against its target: for hold and cartesian (poses and steps move the joints on purpose).
  const bool tool_metric = s.target_kind == "hold" || s.target_kind == "cartesian";
  json.add("rms_error", metrics.rmsError()).add("rms_tool_error", tool_metric ? metrics.rmsToolError() : NAN).add("rms_torque", metrics.rmsTorque());
  // The same against where the links really are (an elastic arm's motors are not its links).
  if (observers.accelerometers) json.add("rms_accel_link_error", observers.accelerometers->rmsError());
  json.add("rms_link_error", observers.links.rmsLinkError()).add("rms_link_tool_error", tool_metric ? observers.links.rmsLinkToolError() : NAN);
  json.add("pd_share", metrics.pdShare()).add("motor_rms_torque", metrics.motorRmsTorque()).add("motor_pd_share", metrics.motorPdShare());
  const Eigen::VectorXd motor_share = metrics.motorPdShare();
  json.add("mean_motor_pd_share", motor_share.size() ? motor_share.mean() : metrics.pdShare().mean());
  if (s.config.target.kind == control::TargetConfig::Kind::Cartesian) json.add("amplitude", sim.controller.target().usedAmplitude());
  if (s.gain_scale.size()) json.add("gain_scale", s.gain_scale);
  if (s.config.transmission.size()) {
    const Eigen::MatrixXd rows = s.config.transmission.transpose();  // row after row
    json.add("transmission", Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(rows.data(), rows.size())));
  }
  addObserverResults(s, observers, json);
  return json.str() + "\n";
}

int run(int argc, char** argv) {
  const Setup s = parse(argc, argv);
  Simulation sim(s);
  Observers observers(s);
  const double wall = simulate(s, sim, observers);
  const std::string text = resultJson(s, sim, observers, wall);
  if (!s.json_path.empty()) {
    std::ofstream file(s.json_path);
    file << text;
    file.close();
    if (!file) throw UsageError("cannot write '" + s.json_path + "'");
  } else {
    std::cout << text;
  }
  std::fprintf(stderr, "gravcomp-experiment: %s: %.1f s simulated in %.1f s (%.1fx real time)\n", s.name.c_str(), sim.plant.time(), wall,
               sim.plant.time() / std::max(wall, 1e-9));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::runReportingErrors("gravcomp-experiment", &run, argc, argv); }
