#include "controller_options.hpp"

#include <cmath>
#include <sstream>

#include "command_line.hpp"
#include "realtime.hpp"
#include "gravcomp/control/raven_gains.hpp"
#include "gravcomp/identification/exciting_poses.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/sensor.hpp"
#include "gravcomp/text.hpp"
#include "gravcomp/urdf.hpp"
#include "lcm_common.hpp"
#include "urdf_arguments.hpp"

#ifndef GRAVCOMP_DEFAULT_URDF
#define GRAVCOMP_DEFAULT_URDF "urdf/raven_left.urdf"
#endif

namespace gravcomp::controller {
namespace {
using cli::parseNumbers;
using cli::UsageError;
using Options = cli::CommandLine;
using control::ControllerConfig;
using control::TargetConfig;

const char* kUsage =
    "usage: gravcomp-controller [--urdf FILE] [--tip LINK] [--base LINK] [--strict] [--folded NAME=VALUE,...]\n"
    "                           [--lcm-url URL] [--mode pd|pd+sg|pd+dg|dg|sg|pd+exact] [--damping error|absolute]\n"
    "  gains:   [--kp v,...] [--kd v,...]  joint space, n (diagonal) or n*n values; RAVEN default: the\n"
    "           software's motor-space gains KP 0.3,0.3,0.15 KD 0.008,0.008,0.012 through the transmission\n"
    "           [--gains FILE]  lines 'kp v ...' and 'kd v ...'\n"
    "           --damping error (default): kd acts on qdot_desired - qdot; absolute: on -qdot\n"
    "  target:  [--target hold|cartesian|joint-sine|waypoints|identify] [--home q,...] [--period S] [--cycles N]\n"
    "           [--amplitude M] (cartesian, default 0.078) [--sine-amp a,...] [--waypoints FILE] (lines t q1 ..)\n"
    "           identify: [--poses N] (4) poses chosen for excitation, each held twice (approached from below,\n"
    "           then from above), [--move-time S] (1.0) and [--hold-time S] (1.5) per hold, in turn, repeating\n"
    "  sensor:  [--sensor-pos x,y,z] [--sensor-rpy r,p,y] [--accel-range M/S2] [--stale-after S] [--ramp-time S]\n"
    "           [--lowpass-hz HZ] (latency 1/(2 pi HZ)) [--level-gravity G]\n"
    "           [--accel-sensor-id ID] (0) the base accelerometer's sensor_id; readings of other sensors are ignored\n"
    "  limits:  [--max-torque v,...] (default: the URDF's effort limits; a joint without one needs it)\n"
    "           [--max-velocity v,...] (joint states faster are rejected; default twice the URDF's velocity)\n"
    "           [--limit-margin RAD,M] (joint states further outside the joint limits are rejected; 0.2,0.02)\n"
    "  clock:   a state is answered when it continues the run followed: its run id, a step forward of at\n"
    "           most [--step-slack S] (0.005) + [--rate-tolerance R] (20) x the time since the last one;\n"
    "           others take over after [--confirm-states N] (3) in a row that continue one another\n"
    "           (a new run id: also [--takeover-silence S] (0.25) without a state of the current run,\n"
    "           longer than the robot repeats an unanswered state)\n"
    "  joints:  [--joint-estimate motor|elastic] (motor) elastic: the joint state is the motors' view (T^-1 m) of\n"
    "           an arm with elastic cables; the links are estimated as q = T^-1 m - K_q^-1 G(q, g), K_q = T^T K T,\n"
    "           and the PD term, the gravity terms and the tool position use the estimate\n"
    "           [--cable-stiffness K,...] per motor at the rotor, N m/rad: the stiffness believed (RAVEN default\n"
    "           the plant's 0.2695,0.04064,0.0008585; another arm's motors are its joints, T = I)\n"
    "           [--gravity-at measured|desired] (measured) desired: G(q_desired, g), constant gravity compensation\n"
    "  payload: [--payload-estimation off|on|verify] (off) an unknown tool on the tool link, estimated while the\n"
    "           arm is quiet (every joint below 0.01 rad/s or m/s, the gyro below 0.01 rad/s): on applies an\n"
    "           estimate within the limits and sure enough (sigma at most 0.02 kg and 0.01 m) through a ramp of at\n"
    "           most [--payload-rate N_M_PER_S] (1) on any joint; verify applies nothing and flags a quiet stretch\n"
    "           that contradicts the URDF's payload; [--payload-max KG] (5) [--payload-radius M] (0.3, from the\n"
    "           tool point) the physical limits; the status says payload_mass, _com, _sigma and _state\n"
    "  other:   [--gap-limit S] [--duration S] [--settle S]\n"
    "           [--rt [--rt-priority P] [--rt-cpu N]] SCHED_FIFO (80), memory locked, pinned to a CPU\n"
    "  Every message is checked (size, finite, limits, stamps); a well-formed one is trusted: LCM has no\n"
    "  authentication, so keep the hub on loopback or a network only the robot uses.\n";

Eigen::MatrixXd gainMatrix(const std::string& name, const std::vector<double>& values, int n) {
  if (static_cast<int>(values.size()) == n) return Eigen::Map<const Eigen::VectorXd>(values.data(), n).asDiagonal();
  if (static_cast<int>(values.size()) == n * n) return Eigen::Map<const Eigen::MatrixXd>(values.data(), n, n).transpose();
  throw UsageError("--" + name + " needs " + std::to_string(n) + " (diagonal) or " + std::to_string(n * n) + " values");
}

Eigen::Vector3d vector3(const Options& o, const std::string& name, const Eigen::Vector3d& fallback) {
  if (!o.count(name)) return fallback;
  const auto v = parseNumbers(name, o.at(name), 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double positive(const Options& o, const std::string& name, double fallback, bool allow_zero = false) {
  return cli::numberOption(o, name, fallback, !allow_zero);
}

// Where the joints are and where gravity is evaluated: --joint-estimate, --cable-stiffness,
// --gravity-at. A RAVEN arm's joint state is T^-1 of its motors; another arm's motors are its joints.
void readJointEstimate(const Options& o, bool raven, int n, ControllerConfig& c) {
  if (raven) c.transmission = raven::motorTransmission();
  const std::string estimate = o.count("joint-estimate") ? o.at("joint-estimate") : "motor";
  if (estimate == "elastic") c.joint_estimate = ControllerConfig::JointEstimate::Elastic;
  else if (estimate != "motor") throw UsageError("--joint-estimate takes motor or elastic, got '" + estimate + "'");
  if (o.count("cable-stiffness")) {
    const std::vector<double> k = parseNumbers("cable-stiffness", o.at("cable-stiffness"), static_cast<std::size_t>(n));
    c.cable_stiffness = Eigen::Map<const Eigen::VectorXd>(k.data(), n);
    if (!c.cable_stiffness.allFinite() || (c.cable_stiffness.array() <= 0).any()) throw UsageError("--cable-stiffness takes positive values");
  } else if (raven) {
    c.cable_stiffness = raven::cableStiffness();
  }
  if (c.joint_estimate == ControllerConfig::JointEstimate::Elastic) {
    if (c.cable_stiffness.size() == 0) throw UsageError("--joint-estimate elastic on this arm needs --cable-stiffness, one per joint (N m/rad)");
    if (c.transmission.size() == 0) c.transmission = Eigen::MatrixXd::Identity(n, n);
  }
  const std::string at = o.count("gravity-at") ? o.at("gravity-at") : "measured";
  if (at == "desired") c.gravity_at = ControllerConfig::GravityAt::Desired;
  else if (at != "measured") throw UsageError("--gravity-at takes measured or desired, got '" + at + "'");
}

// --payload-estimation and its limits.
void readPayload(const Options& o, ControllerConfig& c) {
  const std::string mode = o.count("payload-estimation") ? o.at("payload-estimation") : "off";
  using Estimation = control::PayloadTermConfig::Mode;
  if (mode == "off") c.payload.mode = Estimation::Off;
  else if (mode == "on") c.payload.mode = Estimation::On;
  else if (mode == "verify") c.payload.mode = Estimation::Verify;
  else throw UsageError("--payload-estimation takes off, on or verify, got '" + printable(mode) + "'");
  using control::Mode;
  if (c.payload.mode != Estimation::Off && c.mode != Mode::PD_DG && c.mode != Mode::PD_SG && c.mode != Mode::PD_EXACT)
    throw UsageError("--payload-estimation needs a mode with a PD term (pd+dg, pd+sg or pd+exact): it estimates from what PD holds");
  for (const char* name : {"payload-max", "payload-radius", "payload-rate"})
    if (o.count(name) && c.payload.mode == Estimation::Off) throw UsageError(std::string("--") + name + " needs --payload-estimation on or verify");
  c.payload.estimator.payload_max = positive(o, "payload-max", c.payload.estimator.payload_max);
  c.payload.estimator.payload_radius = positive(o, "payload-radius", c.payload.estimator.payload_radius);
  c.payload.torque_rate = positive(o, "payload-rate", c.payload.torque_rate);
  if (c.payload.estimator.payload_max > 1000) throw UsageError("--payload-max must be at most 1000 kg");
  if (c.payload.estimator.payload_radius > 10) throw UsageError("--payload-radius must be at most 10 m");
  if (c.payload.torque_rate > 1e4) throw UsageError("--payload-rate must be at most 1e4 N m/s");
}

// A positive number of seconds no larger than `most`.
double bounded(const Options& o, const std::string& name, double fallback, double most) {
  const double v = positive(o, name, fallback);
  if (v > most) throw UsageError("--" + name + " must be at most " + std::to_string(static_cast<int>(most)) + " s");
  return v;
}

// Gains and waypoints files: an hour of waypoints at 100 Hz fits; /dev/zero and the like do not.
constexpr std::size_t kMaxLinesFileBytes = std::size_t(64) << 20;

// The lines of the file given to --`option` that hold something, comments (#) left out.
std::vector<std::string> readLines(const std::string& option, const Options& o) {
  const std::string& path = o.at(option);
  std::istringstream file;
  try {
    file.str(readTextFile(path, kMaxLinesFileBytes, "--" + option + " file"));
  } catch (const Error& e) {  // the core's plain Error, as a bad command line
    throw UsageError(e.what());
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') lines.push_back(line.substr(first));
  }
  return lines;
}

std::string spacesToCommas(std::string text) {
  std::string out;
  bool pending = false;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      pending = !out.empty();
    } else {
      if (pending) out += ',';
      out += c;
      pending = false;
    }
  }
  return out;
}
}  // namespace

const char* controllerUsage() { return kUsage; }

namespace {
// Gains: the RAVEN software's by default for a RAVEN arm, else 100 and 5 per joint; then a gains
// file, then --kp / --kd.
void readGains(const Options& o, bool raven, int n, ControllerConfig& c) {
  if (raven) {
    control::ravenJointGains(c.kp, c.kd);
  } else {
    c.kp = Eigen::MatrixXd::Identity(n, n) * 100.0;
    c.kd = Eigen::MatrixXd::Identity(n, n) * 5.0;
  }
  if (o.count("gains")) {
    for (const std::string& line : readLines("gains", o)) {
      const std::string key = line.substr(0, line.find_first_of(" \t"));
      const std::string rest = spacesToCommas(line.substr(key.size()));
      if (key == "kp") c.kp = gainMatrix("kp", parseNumbers("kp", rest), n);
      else if (key == "kd") c.kd = gainMatrix("kd", parseNumbers("kd", rest), n);
      else throw UsageError("gains file: unknown line '" + key + "' (kp or kd)");
    }
  }
  if (o.count("kp")) c.kp = gainMatrix("kp", parseNumbers("kp", o.at("kp")), n);
  if (o.count("kd")) c.kd = gainMatrix("kd", parseNumbers("kd", o.at("kd")), n);
  if (o.count("max-torque")) {
    const auto v = parseNumbers("max-torque", o.at("max-torque"), static_cast<std::size_t>(n));
    c.max_torque = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }
  if (o.count("max-velocity")) {
    const auto v = parseNumbers("max-velocity", o.at("max-velocity"), static_cast<std::size_t>(n));
    c.max_velocity = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }
  if (o.count("limit-margin")) {
    const auto v = parseNumbers("limit-margin", o.at("limit-margin"), 2);
    if (v[0] < 0 || v[1] < 0) throw UsageError("--limit-margin takes two non-negative numbers: rad,m");
    c.limit_margin_rad = v[0];
    c.limit_margin_m = v[1];
  }
}

TargetConfig::Kind targetKind(const std::string& name) {
  if (name == "hold") return TargetConfig::Kind::Hold;
  if (name == "cartesian") return TargetConfig::Kind::Cartesian;
  if (name == "joint-sine") return TargetConfig::Kind::JointSine;
  if (name == "waypoints") return TargetConfig::Kind::JointWaypoints;
  if (name == "identify") return TargetConfig::Kind::HoldSequence;
  throw UsageError("unknown target '" + name + "' (hold, cartesian, joint-sine, waypoints, identify)");
}

// The target: home (the RAVEN's, else zeros within the limits), kind, period, amplitudes, waypoints.
void readTarget(const Options& o, bool raven, const Chain<double, Dynamic>& chain, TargetConfig& t) {
  const int n = chain.size();
  if (o.count("home")) {
    const auto v = parseNumbers("home", o.at("home"), static_cast<std::size_t>(n));
    t.home = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  } else if (raven) {
    t.home = raven::home();
  } else {
    t.home = Eigen::VectorXd::Zero(n).cwiseMax(chain.lowerLimits()).cwiseMin(chain.upperLimits());
  }
  t.kind = targetKind(o.count("target") ? o.at("target") : "hold");
  t.period = positive(o, "period", 4.0);
  const double cycles = positive(o, "cycles", 2.0);
  if (cycles != std::floor(cycles) || cycles > 1000) throw UsageError("--cycles must be a whole number from 1 to 1000");
  t.cycles = static_cast<int>(cycles);
  t.amplitude = positive(o, "amplitude", 0.078);
  if (t.kind == TargetConfig::Kind::JointSine) {
    const auto v = parseNumbers("sine-amp", o.count("sine-amp") ? o.at("sine-amp") : std::string(), static_cast<std::size_t>(n));
    t.sine_amplitude = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }
  if (t.kind == TargetConfig::Kind::HoldSequence) {
    const double poses = positive(o, "poses", 4.0);
    if (poses != std::floor(poses) || poses > 1000) throw UsageError("--poses must be a whole number from 1 to 1000");
    t.hold_poses = identification::excitingPoses(chain, static_cast<int>(poses));
    t.move_time = positive(o, "move-time", 1.0);
    t.hold_time = positive(o, "hold-time", 1.5);
  }
  if (t.kind == TargetConfig::Kind::JointWaypoints) {
    if (!o.count("waypoints")) throw UsageError("--target waypoints needs --waypoints FILE");
    for (const std::string& line : readLines("waypoints", o)) {
      const auto v = parseNumbers("waypoints", spacesToCommas(line));
      t.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    }
  }
}

// The accelerometer's mounting and safeguards; the gyro shares its mounting and staleness.
void readSensors(const Options& o, ControllerConfig& c) {
  control::AccelerometerConfig& a = c.accel;
  a.position = vector3(o, "sensor-pos", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = vector3(o, "sensor-rpy", Eigen::Vector3d::Zero());
  a.rotation_base_sensor = rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  a.range = positive(o, "accel-range", 2.0 * kStandardGravity);
  a.stale_after = positive(o, "stale-after", 0.1);
  a.ramp_time = positive(o, "ramp-time", 1.0, true);
  a.lowpass_hz = positive(o, "lowpass-hz", 0.0, true);
  a.level_gravity = positive(o, "level-gravity", kStandardGravity);
  c.gyro.rotation_base_sensor = a.rotation_base_sensor;
  c.gyro.stale_after = a.stale_after;
}
}  // namespace

ControllerOptions parseControllerOptions(int argc, char** argv) {
  const Options o = cli::parseOptions(argc, argv,
      {"urdf", "tip", "base", "strict", "folded", "lcm-url", "mode", "kp", "kd", "gains", "target", "home", "period", "cycles", "amplitude", "sine-amp",
       "waypoints", "poses", "move-time", "hold-time", "sensor-pos", "sensor-rpy", "accel-range", "stale-after", "ramp-time", "lowpass-hz", "level-gravity",
       "max-torque", "max-velocity", "limit-margin", "damping", "step-slack", "rate-tolerance", "confirm-states", "takeover-silence", "gap-limit", "duration",
       "settle", "rt", "rt-priority", "rt-cpu", "joint-estimate", "cable-stiffness", "gravity-at", "accel-sensor-id",
       "payload-estimation", "payload-max", "payload-radius", "payload-rate", "help"},
      {"strict", "rt"}, {"folded"});
  ControllerOptions out;
  if (o.count("help")) {
    out.help = true;
    return out;
  }
  out.lcm_url = o.count("lcm-url") ? o.at("lcm-url") : apps::DEFAULT_LCM_URL;
  out.chain = std::make_shared<Chain<double, Dynamic>>(
      loadUrdf<double, Dynamic>(o.count("urdf") ? o.at("urdf") : GRAVCOMP_DEFAULT_URDF, cli::urdfOptions(o)));
  cli::applyFoldedPositions(*out.chain, cli::foldedPositions(o));
  const bool raven = raven::isRavenArm(*out.chain);
  const std::string mode = o.count("mode") ? o.at("mode") : "pd+dg";
  if (!control::parseMode(mode, out.config.mode)) throw UsageError("unknown mode '" + mode + "' (" + control::kModeNames + ")");
  const std::string damping = o.count("damping") ? o.at("damping") : "error";
  if (damping == "error") out.config.damping = control::Damping::VelocityError;
  else if (damping == "absolute") out.config.damping = control::Damping::AbsoluteVelocity;
  else throw UsageError("unknown damping '" + damping + "' (error, absolute)");
  out.config.clock.step_slack = bounded(o, "step-slack", 0.005, 3600.0);
  out.config.clock.rate_tolerance = positive(o, "rate-tolerance", 20.0);
  if (out.config.clock.rate_tolerance < 1 || out.config.clock.rate_tolerance > 1e6) throw UsageError("--rate-tolerance must be from 1 to 1e6");
  out.config.clock.takeover_silence = bounded(o, "takeover-silence", 0.25, 3600.0);
  const double confirm = positive(o, "confirm-states", 3.0);
  if (confirm != std::floor(confirm) || confirm > 1000) throw UsageError("--confirm-states must be a whole number from 1 to 1000");
  out.config.clock.confirm_states = static_cast<int>(confirm);
  readGains(o, raven, out.chain->size(), out.config);
  readJointEstimate(o, raven, out.chain->size(), out.config);
  readTarget(o, raven, *out.chain, out.config.target);
  readSensors(o, out.config);
  readPayload(o, out.config);
  out.gap_limit = bounded(o, "gap-limit", 0.05, 60.0);
  out.rt = cli::realtimeRequest(o);
  out.duration = positive(o, "duration", 0.0, true);
  out.settle = positive(o, "settle", 0.0, true);
  const double id = positive(o, "accel-sensor-id", 0.0, true);
  if (id != std::floor(id) || id > 2147483647.0) throw UsageError("--accel-sensor-id takes a whole number");
  out.accel_sensor_id = static_cast<int>(id);
  return out;
}

}  // namespace gravcomp::controller
