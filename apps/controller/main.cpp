// gravcomp-controller: PD, PD+SG, PD+DG, DG alone or PD+exact for any URDF arm, over LCM.
//
// Two threads: the LCM thread decodes each message into a persistent slot and hands it over
// through a lock-free LatestValue (a POSIX semaphore wakes the control thread); the control
// thread runs one tick per joint state — decode, compensation + PD, encode — without allocating,
// and reports a plant gap when joint states stop coming.

#include <semaphore.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "command_line.hpp"
#include "channels.hpp"
#include "controller_options.hpp"
#include "gravcomp/urdf.hpp"
#include "latest_value.hpp"
#include "lcm_common.hpp"
#include "run_summary.hpp"

namespace {

using namespace gravcomp::controller;
using gravcomp_lcm::lcmt_accelerometer;
using gravcomp_lcm::lcmt_controller_status;
using gravcomp_lcm::lcmt_gyro;
using gravcomp_lcm::lcmt_joint_state;
using gravcomp_lcm::lcmt_torque_command;

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

// What the LCM thread hands to the control thread.
struct Inbox {
  LatestValue<lcmt_joint_state> state;
  LatestValue<lcmt_accelerometer> accel;
  LatestValue<lcmt_gyro> gyro;
  std::atomic<int> malformed{0};
  // Counted here, where they arrive: the hand-off keeps only the newest reading, so a burst of
  // bad ones would otherwise count as one.
  std::atomic<int> sensor_nan{0}, sensor_malformed{0};
  sem_t state_ready;
};

template <typename Message>
bool decodeInto(const lcm_recv_buf_t* buffer, Message& message) {
  return message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) == static_cast<int>(buffer->data_size);
}

void onJointState(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  if (!decodeInto(buffer, inbox.state.writeSlot())) {
    inbox.malformed.fetch_add(1);
    return;
  }
  inbox.state.commit();
  sem_post(&inbox.state_ready);
}
bool allFinite(const double (&values)[3]) { return std::isfinite(values[0]) && std::isfinite(values[1]) && std::isfinite(values[2]); }

// A sensor message that does not decode, or holds a NaN, is counted and never handed over.
template <typename Message, typename Field>
void offerSensor(const lcm_recv_buf_t* buffer, LatestValue<Message>& slot, Field field, Inbox& inbox) {
  Message& message = slot.writeSlot();
  if (!decodeInto(buffer, message)) {
    inbox.sensor_malformed.fetch_add(1);
  } else if (!allFinite(message.*field)) {
    inbox.sensor_nan.fetch_add(1);
  } else {
    slot.commit();
  }
}
void onAccel(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  offerSensor(buffer, inbox.accel, &lcmt_accelerometer::specific_force, inbox);
}
void onGyro(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  offerSensor(buffer, inbox.gyro, &lcmt_gyro::angular_velocity, inbox);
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
// summary. Nothing here allocates after construction.
class ControlLoop {
 public:
  ControlLoop(const ControllerOptions& options, lcm::LCM& lcm)
      : options_(options),
        controller_(*options.chain, options.config),
        commands_(lcm, gravcomp::channels::GRAVCOMP_COMMAND),
        statuses_(lcm, gravcomp::channels::GRAVCOMP_STATUS),
        summary_(options.chain->size(), options.settle),
        last_state_(std::chrono::steady_clock::now()) {}

  const Controller& controller() const { return controller_; }

  // No joint state for longer than --gap-limit: flagged in the status and counted.
  void checkGap(std::chrono::steady_clock::time_point now) {
    const auto gap_us = std::chrono::duration_cast<std::chrono::microseconds>(now - last_state_).count();
    if (!seen_state_ || gap_us <= options_.gap_limit * 1e6) return;
    controller_.reportGap(gravcomp::apps::utimeNow(), gap_us, status_);
    statuses_.send(status_);
    summary_.noteGap(gap_us);
  }

  // Everything the LCM thread handed over since the last wake-up; a new joint state is answered.
  void serve(Inbox& inbox, std::chrono::steady_clock::time_point now) {
    if (inbox.accel.take(accel_)) controller_.onAccelerometer(accel_);
    if (inbox.gyro.take(gyro_)) controller_.onGyro(gyro_);
    for (int bad = inbox.malformed.exchange(0); bad > 0; --bad) controller_.onMalformedState();
    for (int bad = inbox.sensor_malformed.exchange(0); bad > 0; --bad) controller_.onMalformedSensor();
    for (int bad = inbox.sensor_nan.exchange(0); bad > 0; --bad) controller_.onNonFiniteSensor();
    if (!inbox.state.take(state_)) return;
    seen_state_ = true;
    last_state_ = now;
    // A lockstep plant repeats a state whose answer it has not seen: answer it again, unchanged,
    // so that the run stays deterministic.
    if (answered_any_ && state_.utime == command_.state_utime) {
      commands_.send(command_);
      return;
    }
    const bool ok = controller_.tick(state_, gravcomp::apps::utimeNow(), command_, status_);
    answered_any_ = answered_any_ || ok;
    if (!ok && controller_.lastRejectedJointCount() != 0 && !warned_size_) {
      std::fprintf(stderr, "gravcomp-controller: rejecting joint states with %d joints: the model has %d (wrong URDF or tip?)\n",
                   controller_.lastRejectedJointCount(), options_.chain->size());
      warned_size_ = true;
    }
    if (ok) commands_.send(command_);
    statuses_.send(status_);
    if (ok) summary_.add(state_.utime, status_);
  }

  void printSummary() const { summary_.print(modeName(options_.config.mode), status_); }

 private:
  const ControllerOptions& options_;
  Controller controller_;
  Outbox<lcmt_torque_command> commands_;
  Outbox<lcmt_controller_status> statuses_;
  RunSummary summary_;
  lcmt_joint_state state_{};
  lcmt_accelerometer accel_{};
  lcmt_gyro gyro_{};
  lcmt_torque_command command_{};
  lcmt_controller_status status_{};
  std::chrono::steady_clock::time_point last_state_;
  bool seen_state_ = false, warned_size_ = false, answered_any_ = false;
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
  ControlLoop loop(options, *lcm);
  if (options.config.target.kind == TargetConfig::Kind::Cartesian)
    std::printf("gravcomp-controller: Cartesian amplitude %.1f mm (wanted %.1f mm)\n", loop.controller().target().usedAmplitude() * 1e3,
                options.config.target.amplitude * 1e3);
  Inbox inbox;
  sem_init(&inbox.state_ready, 0, 0);
  lcm_t* raw = lcm->getUnderlyingLCM();
  subscribe(raw, inbox);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::atomic<bool> hub_lost{false};
  std::thread lcm_thread = handleLcm(raw, hub_lost);

  const auto& chain = *options.chain;
  std::printf("gravcomp-controller: %s on %s, %d joints, mode %s\n", options.lcm_url.c_str(), gravcomp::printable(chain.baseName()).c_str(),
              chain.size(), modeName(options.config.mode));
  std::fflush(stdout);
  const auto started = std::chrono::steady_clock::now();
  while (!g_stop) {
    if (options.duration > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > options.duration) break;
    const timespec deadline = deadlineIn(options.gap_limit);
    const bool woke = sem_timedwait(&inbox.state_ready, &deadline) == 0;
    const auto now = std::chrono::steady_clock::now();
    loop.checkGap(now);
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
    std::cerr << "gravcomp-controller: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gravcomp-controller: " << e.what() << "\n";
  }
  return 2;
}
