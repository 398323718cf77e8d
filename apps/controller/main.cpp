// gravcomp-controller: gravcomp::control behind LCM, for any URDF arm.
//
// One thread: LCM's handler decodes each message into a persistent slot and hands it to the
// controller at once — sensor readings to its estimators, every joint state to a tick whose
// answer is encoded and published before the next message is read, so that every state is
// judged (and every bad one counted) in order. Between messages it reports a plant gap when
// joint states stop coming. Nothing per message allocates, throws or locks. The control law is
// the library's; this file only moves messages.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <gravcomp_lcm/channels.hpp>
#include "command_line.hpp"
#include "controller_options.hpp"
#include "gravcomp/urdf.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "lcm_adapter.hpp"
#include "lcm_common.hpp"
#include "stop_signals.hpp"
#include "run_summary.hpp"

namespace {

using namespace gravcomp::controller;
using gravcomp::control::Controller;
using gravcomp::control::TickVerdict;
using gravcomp_lcm::lcmt_accelerometer;
using gravcomp_lcm::lcmt_controller_status;
using gravcomp_lcm::lcmt_gyro;
using gravcomp_lcm::lcmt_joint_state;
using gravcomp_lcm::lcmt_torque_command;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

template <typename Message>
bool decodeInto(const lcm_recv_buf_t* buffer, Message& message) {
  return message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) == static_cast<int>(buffer->data_size);
}

// Encodes into a buffer sized once at start-up and publishes it.
template <typename Message>
class Outbox {
 public:
  Outbox(lcm::LCM& lcm, const char* channel) : lcm_(lcm), channel_(channel) { bytes_.resize(static_cast<std::size_t>(Message().getEncodedSize())); }
  void send(const Message& message) {
    const int size = message.encode(bytes_.data(), 0, static_cast<int>(bytes_.size()));
    if (size > 0) lcm_publish(lcm_.getUnderlyingLCM(), channel_, bytes_.data(), static_cast<unsigned>(size));
  }

 private:
  lcm::LCM& lcm_;
  const char* channel_;
  std::vector<unsigned char> bytes_;
};

// A run: each message as it arrives, gaps between them, the metrics. Nothing here allocates
// after construction.
class ControlLoop {
 public:
  ControlLoop(const ControllerOptions& options, lcm::LCM& lcm)
      : options_(options),
        controller_(*options.chain, options.config),
        commands_(lcm, gravcomp::channels::GRAVCOMP_COMMAND),
        statuses_(lcm, gravcomp::channels::GRAVCOMP_STATUS),
        metrics_(options.chain->size(), options.settle),
        started_(Clock::now()),
        last_state_(started_) {}

  const Controller& controller() const { return controller_; }

  void subscribe(lcm_t* raw) {
    lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_JOINT_STATE, &ControlLoop::onJointState, this);
    lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_ACCEL, &ControlLoop::onAccel, this);
    lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_GYRO, &ControlLoop::onGyro, this);
  }

  // No joint state for longer than --gap-limit: flagged in a status once per gap limit, and counted.
  void checkGap() {
    const auto now = Clock::now();
    const auto gap_us = std::chrono::duration_cast<std::chrono::microseconds>(now - last_state_).count();
    if (!seen_state_ || gap_us <= options_.gap_limit * 1e6) return;
    if (std::chrono::duration<double>(now - last_gap_report_).count() < options_.gap_limit) return;
    last_gap_report_ = now;
    controller_.reportGap(gap_us);
    fillStatus(controller_, gravcomp::apps::utimeNow(), status_);
    statuses_.send(status_);
    metrics_.noteGap(gap_us);
  }

  // Once: joint states of the wrong size mean a wrong model.
  void warnAboutSize() {
    if (warned_size_ || controller_.lastRejectedJointCount() < 0) return;
    std::fprintf(stderr, "gravcomp-controller: rejecting joint states with %ld joints: the model has %d (wrong URDF or tip?)\n",
                 controller_.lastRejectedJointCount(), options_.chain->size());
    warned_size_ = true;
  }

  void printSummary() const { gravcomp::controller::printSummary(gravcomp::control::modeName(options_.config.mode), metrics_, controller_.output(),
                                                                   options_.config.payload.mode != gravcomp::control::PayloadTermConfig::Mode::Off); }

 private:
  static void onJointState(const lcm_recv_buf_t* buffer, const char*, void* user) { static_cast<ControlLoop*>(user)->answer(buffer); }
  static void onAccel(const lcm_recv_buf_t* buffer, const char*, void* user) {
    auto& self = *static_cast<ControlLoop*>(user);
    if (!decodeInto(buffer, self.accel_)) return self.controller_.countUndecodable();
    if (self.accel_.sensor_id != self.options_.accel_sensor_id) return;  // another sensor (on a link, say): not the base's
    (void)self.controller_.offerAccelerometer(self.accel_.utime, Eigen::Map<const Eigen::Vector3d>(self.accel_.specific_force));
  }
  static void onGyro(const lcm_recv_buf_t* buffer, const char*, void* user) {
    auto& self = *static_cast<ControlLoop*>(user);
    if (!decodeInto(buffer, self.gyro_)) return self.controller_.countUndecodable();
    (void)self.controller_.offerGyro(self.gyro_.utime, Eigen::Map<const Eigen::Vector3d>(self.gyro_.angular_velocity));
  }

  void answer(const lcm_recv_buf_t* buffer) {
    const auto now = Clock::now();
    seen_state_ = true;
    last_state_ = now;
    if (!decodeInto(buffer, state_)) {
      controller_.countUndecodable();
      return;
    }
    const auto since_start = std::chrono::duration_cast<std::chrono::microseconds>(now - started_).count();
    const TickVerdict verdict = controller_.tick(jointStateOf(state_), since_start);
    const std::int64_t utime = gravcomp::apps::utimeNow();
    // A repeat (a lockstep plant asking again) gets the same answer, so the run stays deterministic.
    if (verdict == TickVerdict::Repeated) {
      commands_.send(command_);
      return;
    }
    if (verdict == TickVerdict::Commanded) {
      fillCommand(controller_.output(), utime, command_);
      commands_.send(command_);
      metrics_.add(controller_.output());
    }
    fillStatus(controller_, utime, status_);
    statuses_.send(status_);
  }

  const ControllerOptions& options_;
  Controller controller_;
  Outbox<lcmt_torque_command> commands_;
  Outbox<lcmt_controller_status> statuses_;
  gravcomp::control::RunMetrics metrics_;
  lcmt_joint_state state_{};
  lcmt_accelerometer accel_{};
  lcmt_gyro gyro_{};
  lcmt_torque_command command_{};
  lcmt_controller_status status_{};
  Clock::time_point started_, last_state_, last_gap_report_{};
  bool seen_state_ = false, warned_size_ = false;
};

int run(int argc, char** argv) {
  const ControllerOptions options = parseControllerOptions(argc, argv);
  if (options.help) {
    std::cout << controllerUsage();
    return 0;
  }
  auto lcm = gravcomp::apps::openLcm(options.lcm_url);
  if (options.chain->size() > lcmt_joint_state::MAX_JOINTS)
    throw gravcomp::control::ConfigError("the messages carry at most " + std::to_string(lcmt_joint_state::MAX_JOINTS) + " joints, the chain has " +
                                         std::to_string(options.chain->size()));
  ControlLoop loop(options, *lcm);
  if (options.config.target.kind == gravcomp::control::TargetConfig::Kind::Cartesian)
    std::printf("gravcomp-controller: Cartesian amplitude %.1f mm (wanted %.1f mm)\n", loop.controller().target().usedAmplitude() * 1e3,
                options.config.target.amplitude * 1e3);
  lcm_t* raw = lcm->getUnderlyingLCM();
  loop.subscribe(raw);
  gravcomp::cli::stopOnSignals(onSignal);

  const auto& chain = *options.chain;
  if (const std::string rt = gravcomp::cli::enableRealtime(options.rt); !rt.empty()) std::printf("gravcomp-controller: --rt: %s\n", rt.c_str());
  std::printf("gravcomp-controller: %s on %s, %d joints, mode %s\n", options.lcm_url.c_str(), gravcomp::printable(chain.baseName()).c_str(),
              chain.size(), gravcomp::control::modeName(options.config.mode));
  std::fflush(stdout);
  // LCM closes its socket when the hub goes away (and would abort on the next wait): that ends the run.
  const int wait_ms = std::max(1, static_cast<int>(std::min(20.0, options.gap_limit * 1e3 / 2)));
  const auto started = Clock::now();
  bool hub_lost = false;
  while (!g_stop) {
    if (options.duration > 0 && std::chrono::duration<double>(Clock::now() - started).count() > options.duration) break;
    if (lcm_get_fileno(raw) < 0 || lcm_handle_timeout(raw, wait_ms) < 0) {
      hub_lost = !g_stop;  // a signal interrupts the wait too
      break;
    }
    loop.checkGap();
    loop.warnAboutSize();
  }
  loop.printSummary();
  if (hub_lost) {
    std::fprintf(stderr, "gravcomp-controller: lost the LCM hub at %s\n", options.lcm_url.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-controller", &run, argc, argv); }
