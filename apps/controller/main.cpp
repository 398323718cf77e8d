// gravcomp-controller: gravcomp::control behind LCM, for any URDF arm.
//
// Two threads: the LCM thread decodes each message; sensor readings go straight into the
// controller's estimators (which check and count them there), joint states into a lock-free
// LatestValue (a POSIX semaphore wakes the control thread). The control thread runs one tick
// per joint state and encodes the answer, without allocating, and reports a plant gap when
// joint states stop coming. The control law is the library's; this file only moves messages.

#include <semaphore.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "channels.hpp"
#include "command_line.hpp"
#include "controller_options.hpp"
#include "gravcomp/control/latest_value.hpp"
#include "gravcomp/urdf.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "lcm_adapter.hpp"
#include "lcm_common.hpp"
#include "run_summary.hpp"

namespace {

using namespace gravcomp::controller;
using gravcomp::control::Controller;
using gravcomp::control::LatestValue;
using gravcomp::control::TickVerdict;
using gravcomp_lcm::lcmt_accelerometer;
using gravcomp_lcm::lcmt_controller_status;
using gravcomp_lcm::lcmt_gyro;
using gravcomp_lcm::lcmt_joint_state;
using gravcomp_lcm::lcmt_torque_command;

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

// What the LCM thread works with. Sensor messages are decoded into their own slots (only that
// thread touches them) and offered to the controller at once.
struct Inbox {
  explicit Inbox(Controller& c) : controller(c) {}
  Controller& controller;
  LatestValue<lcmt_joint_state> state;
  lcmt_accelerometer accel{};
  lcmt_gyro gyro{};
  sem_t state_ready;
};

template <typename Message>
bool decodeInto(const lcm_recv_buf_t* buffer, Message& message) {
  return message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) == static_cast<int>(buffer->data_size);
}

void onJointState(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  lcmt_joint_state& state = inbox.state.writeSlot();
  if (!decodeInto(buffer, state)) {
    inbox.controller.countUndecodable();
    return;
  }
  // Checked and counted here: the hand-off keeps only the newest, so a burst would count as one.
  if (inbox.controller.screen(jointStateOf(state)) != TickVerdict::Commanded) return;
  inbox.state.commit();
  sem_post(&inbox.state_ready);
}
void onAccel(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  if (!decodeInto(buffer, inbox.accel)) return inbox.controller.countUndecodable();
  (void)inbox.controller.offerAccelerometer(inbox.accel.utime, Eigen::Map<const Eigen::Vector3d>(inbox.accel.specific_force));
}
void onGyro(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  if (!decodeInto(buffer, inbox.gyro)) return inbox.controller.countUndecodable();
  (void)inbox.controller.offerGyro(inbox.gyro.utime, Eigen::Map<const Eigen::Vector3d>(inbox.gyro.angular_velocity));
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

timespec deadlineIn(double seconds) {
  timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  const long nanos = static_cast<long>(seconds * 1e9);
  t.tv_sec += (t.tv_nsec + nanos) / 1000000000L;
  t.tv_nsec = (t.tv_nsec + nanos) % 1000000000L;
  return t;
}

// The control thread's side of a run: it answers each joint state, reports gaps and keeps the
// metrics. Nothing here allocates after construction.
class ControlLoop {
 public:
  ControlLoop(const ControllerOptions& options, lcm::LCM& lcm)
      : options_(options),
        controller_(*options.chain, options.config),
        commands_(lcm, gravcomp::channels::GRAVCOMP_COMMAND),
        statuses_(lcm, gravcomp::channels::GRAVCOMP_STATUS),
        metrics_(options.chain->size(), options.settle),
        started_(std::chrono::steady_clock::now()),
        last_state_(started_) {}

  Controller& controller() { return controller_; }

  // No joint state for longer than --gap-limit: flagged in the status and counted.
  void checkGap(std::chrono::steady_clock::time_point now) {
    const auto gap_us = std::chrono::duration_cast<std::chrono::microseconds>(now - last_state_).count();
    if (!seen_state_ || gap_us <= options_.gap_limit * 1e6) return;
    controller_.reportGap(gap_us);
    fillStatus(controller_, gravcomp::apps::utimeNow(), status_);
    statuses_.send(status_);
    metrics_.noteGap(gap_us);
  }

  // Once: joint states of the wrong size (rejected by the LCM thread) mean a wrong model.
  void warnAboutSize() {
    if (warned_size_ || controller_.lastRejectedJointCount() < 0) return;
    std::fprintf(stderr, "gravcomp-controller: rejecting joint states with %ld joints: the model has %d (wrong URDF or tip?)\n",
                 controller_.lastRejectedJointCount(), options_.chain->size());
    warned_size_ = true;
  }

  // The newest joint state the LCM thread handed over, answered.
  void serve(Inbox& inbox, std::chrono::steady_clock::time_point now) {
    if (!inbox.state.take(state_)) return;
    seen_state_ = true;
    last_state_ = now;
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

  void printSummary() const { gravcomp::controller::printSummary(gravcomp::control::modeName(options_.config.mode), metrics_, controller_.output()); }

 private:
  const ControllerOptions& options_;
  Controller controller_;
  Outbox<lcmt_torque_command> commands_;
  Outbox<lcmt_controller_status> statuses_;
  gravcomp::control::RunMetrics metrics_;
  lcmt_joint_state state_{};
  lcmt_torque_command command_{};
  lcmt_controller_status status_{};
  std::chrono::steady_clock::time_point started_, last_state_;
  bool seen_state_ = false, warned_size_ = false;
};

void subscribe(lcm_t* raw, Inbox& inbox) {
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_JOINT_STATE, onJointState, &inbox);
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_ACCEL, onAccel, &inbox);
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_GYRO, onGyro, &inbox);
}

// The LCM thread. LCM closes its socket when the hub goes away (and would abort on the next
// wait): it stops the run instead.
std::thread handleLcm(lcm_t* raw, std::atomic<bool>& hub_lost) {
  return std::thread([raw, &hub_lost] {
    while (!g_stop) {
      if (lcm_get_fileno(raw) < 0 || lcm_handle_timeout(raw, 20) < 0) {
        hub_lost = true;
        g_stop = true;
      }
    }
  });
}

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
  Inbox inbox(loop.controller());
  sem_init(&inbox.state_ready, 0, 0);
  lcm_t* raw = lcm->getUnderlyingLCM();
  subscribe(raw, inbox);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::atomic<bool> hub_lost{false};
  std::thread lcm_thread = handleLcm(raw, hub_lost);

  const auto& chain = *options.chain;
  std::printf("gravcomp-controller: %s on %s, %d joints, mode %s\n", options.lcm_url.c_str(), gravcomp::printable(chain.baseName()).c_str(),
              chain.size(), gravcomp::control::modeName(options.config.mode));
  std::fflush(stdout);
  const auto started = std::chrono::steady_clock::now();
  while (!g_stop) {
    if (options.duration > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > options.duration) break;
    const timespec deadline = deadlineIn(options.gap_limit);
    const bool woke = sem_timedwait(&inbox.state_ready, &deadline) == 0;
    const auto now = std::chrono::steady_clock::now();
    loop.checkGap(now);
    loop.warnAboutSize();
    if (woke) loop.serve(inbox, now);
  }
  g_stop = true;
  lcm_thread.join();
  sem_destroy(&inbox.state_ready);
  loop.printSummary();
  if (hub_lost) {
    std::fprintf(stderr, "gravcomp-controller: lost the LCM hub at %s\n", options.lcm_url.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const gravcomp::cli::UsageError& e) {
    std::cerr << "gravcomp-controller: " << gravcomp::cli::oneLine(e.what()) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gravcomp-controller: " << gravcomp::cli::oneLine(e.what()) << "\n";
  }
  return 2;
}
