// gravcomp-controller: PD, PD+SG, PD+DG, DG alone or PD+exact for any URDF arm, over LCM.
//
// Two threads: the LCM thread decodes each message into a persistent slot and hands it over
// through a lock-free LatestValue (a POSIX semaphore wakes the control thread); the control
// thread runs one tick per joint state — decode, compensation + PD, encode — without allocating,
// and reports a plant gap when joint states stop coming.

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
void onAccel(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  if (decodeInto(buffer, inbox.accel.writeSlot())) inbox.accel.commit();
}
void onGyro(const lcm_recv_buf_t* buffer, const char*, void* user) {
  Inbox& inbox = *static_cast<Inbox*>(user);
  if (decodeInto(buffer, inbox.gyro.writeSlot())) inbox.gyro.commit();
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

int run(int argc, char** argv) {
  const ControllerOptions options = parseControllerOptions(argc, argv);
  if (options.help) {
    std::cout << controllerUsage();
    return 0;
  }
  const auto& chain = *options.chain;
  Controller controller(chain, options.config);
  if (options.config.target.kind == TargetConfig::Kind::Cartesian)
    std::printf("gravcomp-controller: Cartesian amplitude %.1f mm (wanted %.1f mm)\n", controller.target().usedAmplitude() * 1e3,
                options.config.target.amplitude * 1e3);
  auto lcm = gravcomp::apps::openLcm(options.lcm_url);

  Inbox inbox;
  sem_init(&inbox.state_ready, 0, 0);
  lcm_t* raw = lcm->getUnderlyingLCM();
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_JOINT_STATE, onJointState, &inbox);
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_ACCEL, onAccel, &inbox);
  lcm_subscribe(raw, gravcomp::channels::GRAVCOMP_GYRO, onGyro, &inbox);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  // LCM closes its socket when the hub goes away (and would abort on the next wait): stop instead.
  std::atomic<bool> hub_lost{false};
  std::thread lcm_thread([&] {
    while (!g_stop) {
      if (lcm_get_fileno(raw) < 0 || lcm_handle_timeout(raw, 20) < 0) {
        hub_lost = true;
        g_stop = true;
      }
    }
  });

  Outbox<lcmt_torque_command> commands(*lcm, gravcomp::channels::GRAVCOMP_COMMAND);
  Outbox<lcmt_controller_status> statuses(*lcm, gravcomp::channels::GRAVCOMP_STATUS);
  lcmt_joint_state state{};
  lcmt_accelerometer accel{};
  lcmt_gyro gyro{};
  lcmt_torque_command command{};
  lcmt_controller_status status{};
  RunSummary summary(chain.size(), options.settle);
  const auto started = std::chrono::steady_clock::now();
  auto last_state = started;
  bool seen_state = false, warned_size = false, answered_any = false;
  std::printf("gravcomp-controller: %s on %s, %d joints, mode %s\n", options.lcm_url.c_str(), gravcomp::printable(chain.baseName()).c_str(),
              chain.size(), modeName(options.config.mode));
  std::fflush(stdout);

  while (!g_stop) {
    if (options.duration > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > options.duration) break;
    const timespec deadline = deadlineIn(options.gap_limit);
    const bool woke = sem_timedwait(&inbox.state_ready, &deadline) == 0;
    const auto now = std::chrono::steady_clock::now();
    const auto gap_us = std::chrono::duration_cast<std::chrono::microseconds>(now - last_state).count();
    if (seen_state && gap_us > options.gap_limit * 1e6) {
      controller.reportGap(gravcomp::apps::utimeNow(), gap_us, status);
      statuses.send(status);
      summary.noteGap(gap_us);
    }
    if (!woke) continue;
    if (inbox.accel.take(accel)) controller.onAccelerometer(accel);
    if (inbox.gyro.take(gyro)) controller.onGyro(gyro);
    for (int bad = inbox.malformed.exchange(0); bad > 0; --bad) controller.onMalformedState();
    if (!inbox.state.take(state)) continue;
    seen_state = true;
    last_state = now;
    // A lockstep plant repeats a state whose answer it has not seen: answer it again, unchanged,
    // so that the run stays deterministic.
    if (answered_any && state.utime == command.state_utime) {
      commands.send(command);
      continue;
    }
    const bool ok = controller.tick(state, gravcomp::apps::utimeNow(), command, status);
    answered_any = answered_any || ok;
    if (!ok && controller.lastRejectedJointCount() != 0 && !warned_size) {
      std::fprintf(stderr, "gravcomp-controller: rejecting joint states with %d joints: the model has %d (wrong URDF or tip?)\n",
                   controller.lastRejectedJointCount(), chain.size());
      warned_size = true;
    }
    if (ok) commands.send(command);
    statuses.send(status);
    if (ok) summary.add(state.utime, status);
  }
  g_stop = true;
  lcm_thread.join();
  sem_destroy(&inbox.state_ready);
  summary.print(modeName(options.config.mode), status);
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
