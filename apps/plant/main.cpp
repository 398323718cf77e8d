// gravcomp-plant: the harness's Simbody robot on a moving base, integrated at 1 kHz, over LCM.
//
// Each tick it publishes the joint state (utime = simulation time), and at their rates the
// accelerometer and gyro (noise, clipped to the range) and the truth (base motion, Simbody's hold
// torque); then it applies the latest torque command for one step. Real time: paced by the wall
// clock. Lockstep: waits for the command that answers this tick's state — deterministic.

#include <poll.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <ctime>
#include <vector>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <random>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "command_line.hpp"
#include <gravcomp_lcm/channels.hpp>
#include "gravcomp/simbody/closed_loop.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/simbody/plant.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "gravcomp_lcm/lcmt_plant_truth.hpp"
#include "gravcomp_lcm/lcmt_robot_description.hpp"
#include "gravcomp_lcm/lcmt_torque_command.hpp"
#include "lcm_common.hpp"
#include "stop_signals.hpp"
#include "plant_options.hpp"

namespace {

using namespace gravcomp;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

// The stamps of the joint states this plant sent lately: a command must answer one of them.
class SentStamps {
 public:
  void add(std::int64_t utime) {
    stamps_[next_++ % kKept] = utime;
    newest_ = utime;
    any_ = true;
  }
  bool contains(std::int64_t utime) const {
    if (!any_ || utime > newest_) return false;  // not from the future
    for (std::int64_t s : stamps_)
      if (s == utime) return true;
    return false;
  }

 private:
  static constexpr std::size_t kKept = 256;  // 0.256 s at 1 kHz, far beyond any --command-timeout in use
  std::int64_t stamps_[kKept] = {};
  std::size_t next_ = 0;
  std::int64_t newest_ = 0;
  bool any_ = false;
};

struct CommandInbox {
  gravcomp_lcm::lcmt_torque_command latest{};
  bool have = false;
  long received = 0, rejected = 0;
  int joints = 0;
  std::int64_t run_id = 0;  // this run's: commands for another (an old log replayed, say) are rejected
  SentStamps sent;
};

// A command counts only when it answers a state this plant sent: this run, a stamp it published
// (so none from the future), one finite torque per joint.
bool answersThisPlant(const gravcomp_lcm::lcmt_torque_command& command, const CommandInbox& inbox) {
  if (command.num_joints != inbox.joints || command.run_id != inbox.run_id || !inbox.sent.contains(command.state_utime)) return false;
  for (int i = 0; i < inbox.joints; ++i)
    if (!std::isfinite(command.torque[i])) return false;
  return true;
}

void onCommand(const lcm_recv_buf_t* buffer, const char*, void* user) {
  auto& inbox = *static_cast<CommandInbox*>(user);
  gravcomp_lcm::lcmt_torque_command command;
  if (command.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) != static_cast<int>(buffer->data_size) ||
      !answersThisPlant(command, inbox)) {
    ++inbox.rejected;
    return;
  }
  // An older answer than the one held (a late or replayed one) does not replace it.
  if (inbox.have && command.state_utime < inbox.latest.state_utime) {
    ++inbox.rejected;
    return;
  }
  inbox.latest = command;
  inbox.have = true;
  ++inbox.received;
}

// Handles LCM traffic for up to `seconds` (sub-millisecond: ppoll on LCM's socket), returning
// early once `done()` holds.
template <typename Done>
void handleFor(lcm_t* lcm, double seconds, Done done) {
  const int fd = lcm_get_fileno(lcm);
  if (fd < 0) throw std::runtime_error("lost the LCM hub");
  const auto until = Clock::now() + std::chrono::duration<double>(std::max(0.0, seconds));
  do {
    const double left = std::chrono::duration<double>(until - Clock::now()).count();
    timespec wait{static_cast<time_t>(std::max(0.0, left)), static_cast<long>(std::fmod(std::max(0.0, left), 1.0) * 1e9)};
    pollfd p{fd, POLLIN, 0};
    if (ppoll(&p, 1, &wait, nullptr) > 0 && lcm_handle(lcm) < 0) {
      if (g_stop) return;  // a signal interrupted the read
      throw std::runtime_error("lost the LCM hub");
    }
  } while (Clock::now() < until && !g_stop && !done());
}

template <typename Message>
void send(lcm::LCM& lcm, const char* channel, const Message& message) {
  lcm.publish(channel, &message);
}

// Each accelerometer's reading of this tick, as its sampler makes them (noise, clipped to the
// range), with its sensor_id; the gyro from the base sensor (ID 0's sampler, the first).
void publishSensors(lcm::LCM& lcm, const simbody::SimbodyPlant& robot, std::int64_t utime, const std::vector<int>& ids,
                    std::vector<simbody::SensorSampler>& samplers) {
  for (std::size_t k = 0; k < samplers.size(); ++k) {
    const simbody::SensorReading reading = samplers[k].sample(robot.sensor(samplers[k].model().mount));
    gravcomp_lcm::lcmt_accelerometer accel{};
    accel.utime = utime;
    accel.sensor_id = ids[k];
    for (int a = 0; a < 3; ++a) accel.specific_force[a] = reading.specific_force[a];
    accel.magnitude = std::sqrt(accel.specific_force[0] * accel.specific_force[0] + accel.specific_force[1] * accel.specific_force[1] +
                                accel.specific_force[2] * accel.specific_force[2]);
    send(lcm, channels::GRAVCOMP_ACCEL, accel);
    if (k > 0) continue;
    gravcomp_lcm::lcmt_gyro gyro{};
    gyro.utime = utime;
    for (int a = 0; a < 3; ++a) gyro.angular_velocity[a] = reading.angular_velocity[a];
    send(lcm, channels::GRAVCOMP_GYRO, gyro);
  }
}

// The base's motion and Simbody's hold torque of the links at this tick.
void publishTruth(lcm::LCM& lcm, const simbody::SimbodyPlant& robot, simbody::SimbodyArm& truth, std::int64_t utime) {
  const simbody::BaseState base = robot.base();
  gravcomp_lcm::lcmt_plant_truth message{};
  message.utime = utime;
  const Eigen::Quaterniond orientation(base.pose.linear());
  const double quaternion[4] = {orientation.w(), orientation.x(), orientation.y(), orientation.z()};
  for (int k = 0; k < 3; ++k) {
    message.base_position[k] = base.pose.translation()[k];
    message.base_linear_velocity[k] = base.linear_velocity[k];
    message.base_angular_velocity[k] = base.angular_velocity[k];
  }
  for (int k = 0; k < 4; ++k) message.base_orientation[k] = quaternion[k];
  message.num_joints = robot.jointCount();
  const Eigen::VectorXd hold = truth.holdTorque(robot.time(), robot.positions()) + robot.attachedHoldTorque();
  for (int i = 0; i < robot.jointCount(); ++i) message.hold_torque[i] = hold[i];
  for (int i = 0; i < robot.jointCount(); ++i) message.external_torque[i] = robot.externalTorque()[i];
  // Where the links are; the joint state says where the motor encoders put them.
  for (int i = 0; i < robot.jointCount(); ++i) message.link_position[i] = robot.positions()[i];
  // What tool changes have put on the arm (the controller is not told).
  for (std::size_t k = 0; k < robot.attachments().size() && message.num_attached < 8; ++k) {
    if (!robot.attached(k)) continue;
    const simbody::Attachment& a = robot.attachments()[k];
    const int slot = message.num_attached++;
    message.attached_mass[slot] = a.mass;
    for (int c = 0; c < 3; ++c) message.attached_com[3 * slot + c] = a.com[c];
    message.attached_joint[slot] = robot.attachmentJoint(k);
  }
  send(lcm, channels::GRAVCOMP_TRUTH, message);
}

gravcomp_lcm::lcmt_joint_state jointState(const simbody::SimbodyPlant& robot, std::int64_t utime, std::int64_t run_id) {
  gravcomp_lcm::lcmt_joint_state state{};
  state.utime = utime;
  state.run_id = run_id;
  state.num_joints = robot.jointCount();
  for (int i = 0; i < robot.jointCount(); ++i) {
    state.position[i] = robot.sensedPositions()[i];  // through the motor encoders, as a RAVEN senses them
    state.velocity[i] = robot.sensedVelocities()[i];
    state.torque[i] = robot.appliedTorque()[i];
  }
  return state;
}

// Lockstep: waits for the command answering `state`, saying the state again every 0.1 s (a
// controller that subscribed late or restarted missed it); gives up after --wait-limit.
void awaitAnswer(lcm::LCM& lcm, const CommandInbox& inbox, const gravcomp_lcm::lcmt_joint_state& state, double wait_limit) {
  const auto waiting = Clock::now();
  const auto answered = [&] { return inbox.have && inbox.latest.state_utime == state.utime; };
  while (!g_stop && !answered()) {
    handleFor(lcm.getUnderlyingLCM(), 0.1, answered);
    if (!answered()) send(lcm, channels::GRAVCOMP_JOINT_STATE, state);
    if (wait_limit > 0 && std::chrono::duration<double>(Clock::now() - waiting).count() > wait_limit)
      throw std::runtime_error("no command for t = " + std::to_string(state.utime * 1e-6) + " s within " +
                               std::to_string(wait_limit) + " s");
  }
}

// A run id no other run will draw: 63 random bits, never zero.
std::int64_t drawRunId() {
  std::random_device device;
  const std::uint64_t bits = (std::uint64_t{device()} << 32) ^ device();
  return static_cast<std::int64_t>((bits >> 1) | 1u);
}

// Real time: when each tick started, for the tick-to-tick jitter printed at the end (storage
// reserved up front: no allocation in the loop for a run of known duration).
class TickTimes {
 public:
  explicit TickTimes(double expected_ticks) { intervals_.reserve(static_cast<std::size_t>(std::clamp(expected_ticks, 0.0, 3.6e6)) + 16); }
  void mark(Clock::time_point now) {
    if (have_ && intervals_.size() < intervals_.capacity()) intervals_.push_back(std::chrono::duration<double>(now - last_).count());
    last_ = now;
    have_ = true;
  }
  // "tick-to-tick jitter ... us": percentiles of |interval - dt|, and the ticks late by more than dt.
  void print(double dt) {
    if (intervals_.empty()) return;
    std::vector<double> deviation;
    deviation.reserve(intervals_.size());
    long late = 0;
    for (double interval : intervals_) {
      deviation.push_back(std::abs(interval - dt) * 1e6);
      late += interval > 2 * dt;
    }
    std::sort(deviation.begin(), deviation.end());
    const auto at = [&](double q) { return deviation[static_cast<std::size_t>(q * static_cast<double>(deviation.size() - 1))]; };
    std::printf("gravcomp-plant: tick-to-tick jitter p50 %.1f us, p99 %.1f us, p99.9 %.1f us, max %.1f us over %zu intervals; %ld ticks "
                "started over a period late\n",
                at(0.5), at(0.99), at(0.999), deviation.back(), deviation.size(), late);
  }

 private:
  std::vector<double> intervals_;
  Clock::time_point last_{};
  bool have_ = false;
};

// Sleeps to an absolute time on the monotonic clock (steady_clock is CLOCK_MONOTONIC on Linux).
void sleepUntil(Clock::time_point when) {
  const auto since = std::chrono::duration_cast<std::chrono::nanoseconds>(when.time_since_epoch()).count();
  timespec t{static_cast<time_t>(since / 1000000000), static_cast<long>(since % 1000000000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR && !g_stop) {
  }
}

struct RunCounts {
  long ticks = 0, missed = 0, without_command = 0;
};

// The command to apply for the state stamped `utime`: the latest one while it is younger than
// --command-timeout (its stamp is one this plant sent, so the age is never negative); without
// one, the brakes (or zero torque), never the last command forever.
void applyCurrentCommand(const CommandInbox& inbox, std::int64_t utime, const plant::PlantAppOptions& o, simbody::SimbodyPlant& robot,
                         Eigen::VectorXd& command, RunCounts& counts) {
  const bool current = inbox.have && static_cast<double>(utime - inbox.latest.state_utime) * 1e-6 <= o.command_timeout;
  if (!current) ++counts.without_command;
  robot.setBrakes(!current && o.brake_on_timeout);
  for (int i = 0; i < command.size(); ++i) command[i] = current ? inbox.latest.torque[i] : 0.0;
}

// The accelerometers (the base's first, with the gyro) as the options describe them. Each has
// its own noise sequence: the base's does not change when another sensor is added.
std::vector<simbody::SensorSampler> sensorSamplers(const plant::PlantAppOptions& o) {
  std::vector<simbody::SensorSampler> out;
  for (const plant::PlantAppOptions::Accelerometer& a : o.accelerometers) {
    simbody::SensorModel sensors;
    sensors.mount = a.mount;
    sensors.accel_rate = o.accel_rate;
    sensors.accel_noise = o.accel_noise;
    sensors.accel_range = o.accel_range;
    sensors.gyro_noise = o.gyro_noise;
    sensors.seed = o.seed + 7919u * static_cast<unsigned>(a.id);
    out.emplace_back(sensors);
  }
  return out;
}

gravcomp_lcm::lcmt_robot_description robotDescription(const plant::PlantAppOptions& o, const simbody::SimbodyPlant& robot) {
  gravcomp_lcm::lcmt_robot_description description;
  description.robot_name = o.urdf;
  description.base_frame = "base";
  description.num_joints = robot.jointCount();
  description.joint_names = robot.jointNames();
  return description;
}

// The start-up lines on stdout: the robot, the mode, the model's errors, the pushes.
void announce(const plant::PlantAppOptions& o, const simbody::SimbodyPlant& robot) {
  std::printf("gravcomp-plant: %s, %d joints, %s, motion '%s', lcm %s, without a command: %s\n", o.urdf.c_str(), robot.jointCount(),
              o.lockstep ? "lockstep" : "real time", o.motion.description.c_str(), o.lcm_url.c_str(),
              o.brake_on_timeout ? "brake" : "zero torque");
  if (o.robot.preset.name != "ideal" || o.robot.preset.model_error || robot.cableModel() == simbody::PlantOptions::CableModel::Elastic ||
      o.plant.encoder_counts > 0 || o.plant.tool_cables.joint >= 0)
    for (const std::string& line : cli::describe(o.robot, o.plant.transmission)) std::printf("gravcomp-plant: %s\n", line.c_str());
  for (const simbody::JointPush& p : o.pushes)
    std::printf("gravcomp-plant: push on joint %d (%s): %g N m or N from %g s for %g s\n", p.joint + 1,
                robot.jointNames()[static_cast<std::size_t>(p.joint)].c_str(), p.value, p.start, p.duration);
  for (std::size_t k = 0; k < robot.attachments().size(); ++k) {
    const simbody::Attachment& a = robot.attachments()[k];
    std::printf("gravcomp-plant: attach %g kg on %s (carried by joint %d) at %g s, centre of mass %g,%g,%g m%s\n", a.mass,
                printable(a.where).c_str(), robot.attachmentJoint(k) + 1, a.attach_time, a.com.x(), a.com.y(), a.com.z(),
                std::isinf(a.detach_time) ? "" : (", detached at " + std::to_string(a.detach_time) + " s").c_str());
  }
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  plant::PlantAppOptions o = plant::parsePlantOptions(argc, argv);
  if (o.help) {
    std::cout << plant::plantUsage();
    return 0;
  }
  simbody::SimbodyPlant robot(o.robot.document, o.motion, o.plant);
  simbody::HarnessOptions truth_options;
  static_cast<simbody::ChainChoice&>(truth_options) = o.plant;  // the same chain as the plant's
  truth_options.gravity = o.plant.gravity;
  simbody::SimbodyArm truth(o.robot.document, o.motion, truth_options);
  const int n = robot.jointCount();
  if (n > gravcomp_lcm::lcmt_joint_state::MAX_JOINTS) throw std::runtime_error("more joints than the messages carry");
  if (o.q0.size() == 0) o.q0 = o.raven ? Eigen::VectorXd(raven::home()) : o.zero_pose;
  if (o.q0.size() != n) throw cli::UsageError("--q0 needs " + std::to_string(n) + " values");
  robot.reset(0.0, o.q0, Eigen::VectorXd::Zero(n));

  auto lcm = apps::openLcm(o.lcm_url);
  CommandInbox inbox;
  inbox.joints = n;
  inbox.run_id = drawRunId();
  lcm_subscribe(lcm->getUnderlyingLCM(), channels::GRAVCOMP_COMMAND, onCommand, &inbox);
  cli::stopOnSignals(onSignal);

  const double dt = 1.0 / o.rate;
  const long accel_every = std::max(1L, std::lround(o.rate / o.accel_rate));
  const long truth_every = std::max(1L, std::lround(o.rate / o.truth_rate));
  const long description_every = std::max(1L, std::lround(o.rate));
  std::vector<simbody::SensorSampler> samplers = sensorSamplers(o);
  std::vector<int> sensor_ids;
  for (const plant::PlantAppOptions::Accelerometer& a : o.accelerometers) sensor_ids.push_back(a.id);
  gravcomp_lcm::lcmt_robot_description description = robotDescription(o, robot);
  announce(o, robot);
  if (const std::string rt = cli::enableRealtime(o.rt); !rt.empty()) std::printf("gravcomp-plant: --rt: %s\n", rt.c_str());
  std::fflush(stdout);
  TickTimes tick_times(o.lockstep ? 0 : o.duration * o.rate);
  const auto started = Clock::now();
  RunCounts counts;
  Eigen::VectorXd command = Eigen::VectorXd::Zero(n), external = Eigen::VectorXd::Zero(n);
  while (!g_stop && (o.duration <= 0 || robot.time() < o.duration - 0.5 * dt)) {
    tick_times.mark(Clock::now());
    const auto utime = static_cast<std::int64_t>(std::llround(robot.time() * 1e6));
    if (!o.pushes.empty()) {
      simbody::pushTorque(o.pushes, robot.time(), external);
      robot.setExternalTorque(external);
    }
    if (counts.ticks % description_every == 0) {
      description.utime = utime;
      send(*lcm, channels::GRAVCOMP_DESCRIPTION, description);
    }
    if (counts.ticks % accel_every == 0) publishSensors(*lcm, robot, utime, sensor_ids, samplers);
    if (counts.ticks % truth_every == 0) publishTruth(*lcm, robot, truth, utime);
    const gravcomp_lcm::lcmt_joint_state state = jointState(robot, utime, inbox.run_id);
    inbox.sent.add(utime);
    send(*lcm, channels::GRAVCOMP_JOINT_STATE, state);

    if (o.lockstep) {
      awaitAnswer(*lcm, inbox, state, o.wait_limit);
    }
    const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((counts.ticks + 1) * dt));
    const auto answered = [&] { return inbox.have && inbox.latest.state_utime == utime; };
    if (!o.lockstep) {
      // Plain: commands are handled until the deadline. --rt: until the answer (or the
      // deadline), then the step, then a sleep to the absolute deadline of the next tick.
      if (o.rt.enabled) handleFor(lcm->getUnderlyingLCM(), std::chrono::duration<double>(deadline - Clock::now()).count(), answered);
      else handleFor(lcm->getUnderlyingLCM(), std::chrono::duration<double>(deadline - Clock::now()).count(), [] { return false; });
      if (!answered()) ++counts.missed;
    }
    if (g_stop) break;
    applyCurrentCommand(inbox, utime, o, robot, command, counts);
    robot.step(command, dt);
    ++counts.ticks;
    if (!o.lockstep && o.rt.enabled) sleepUntil(deadline);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - started).count();
  std::printf("gravcomp-plant: %.3f s simulated in %.3f s, %ld ticks, %ld commands (%ld rejected), %ld ticks without a fresh command, "
              "%ld %s without a valid command\n",
              robot.time(), wall, counts.ticks, inbox.received, inbox.rejected, counts.missed, counts.without_command,
              o.brake_on_timeout ? "braked" : "with zero torque");
  if (!o.lockstep) tick_times.print(dt);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::runReportingErrors("gravcomp-plant", &run, argc, argv); }
