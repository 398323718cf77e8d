// The controller's tick (bytes in -> compensation + PD -> bytes out) and the LCM round trip
// plant -> controller -> plant on loopback, with the real gravcomp-hub and gravcomp-controller.
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <regex>
#include <vector>

#include <benchmark/benchmark.h>
#include <lcm/lcm-cpp.hpp>

#include "gravcomp/control.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "gravcomp_lcm/lcmt_torque_command.hpp"
#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_gyro.hpp"
#include "lcm_adapter.hpp"
#include "lcm_common.hpp"
#include "process.hpp"

namespace {
using namespace gravcomp::control;

template <typename Message>
std::vector<unsigned char> bytesOf(const Message& m) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

void tick(benchmark::State& bench, Mode mode, TargetConfig::Kind target) {
  static const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  ControllerConfig config;
  config.mode = mode;
  ravenJointGains(config.kp, config.kd);
  config.target.home = gravcomp::raven::home();
  config.target.kind = target;
  Controller controller(chain, config);
  std::vector<std::vector<unsigned char>> states;
  for (int k = 0; k < 64; ++k) {
    gravcomp_lcm::lcmt_joint_state s{};
    s.utime = 1000 * k;
    s.num_joints = 3;
    for (int i = 0; i < 3; ++i) s.position[i] = gravcomp::raven::home()[i] + 1e-3 * std::sin(0.1 * k + i);
    states.push_back(bytesOf(s));
  }
  gravcomp_lcm::lcmt_accelerometer accel{};
  accel.specific_force[1] = 3.0;
  accel.specific_force[2] = 9.3;
  const auto accel_bytes = bytesOf(accel);
  gravcomp_lcm::lcmt_joint_state state{};
  gravcomp_lcm::lcmt_torque_command command{};
  gravcomp_lcm::lcmt_controller_status status{};
  std::vector<unsigned char> command_bytes(static_cast<std::size_t>(command.getEncodedSize()));
  std::vector<unsigned char> status_bytes(static_cast<std::size_t>(status.getEncodedSize()));
  std::size_t k = 0;
  std::int64_t utime = 0;
  for (auto _ : bench) {
    const auto& bytes = states[k++ % states.size()];
    accel.decode(accel_bytes.data(), 0, static_cast<int>(accel_bytes.size()));
    accel.utime = utime;
    (void)controller.offerAccelerometer(accel.utime, Eigen::Map<const Eigen::Vector3d>(accel.specific_force));
    state.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
    state.utime = utime;
    utime += 1000;
    if (commands(controller.tick(gravcomp::controller::jointStateOf(state), utime)))
      gravcomp::controller::fillCommand(controller.output(), utime, command);
    gravcomp::controller::fillStatus(controller, utime, status);
    benchmark::DoNotOptimize(command.encode(command_bytes.data(), 0, static_cast<int>(command_bytes.size())));
    benchmark::DoNotOptimize(status.encode(status_bytes.data(), 0, static_cast<int>(status_bytes.size())));
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(tick, raven_pd_dg_hold, Mode::PD_DG, TargetConfig::Kind::Hold)->Name("tick/raven/pd+dg/hold");
BENCHMARK_CAPTURE(tick, raven_pd_exact_cartesian, Mode::PD_EXACT, TargetConfig::Kind::Cartesian)->Name("tick/raven/pd+exact/cartesian");

// The hub and a controller, started once for the whole program.
struct Loop {
  std::unique_ptr<gravcomp::testing::Child> hub, controller;
  std::unique_ptr<lcm::LCM> lcm;
  gravcomp_lcm::lcmt_torque_command last{};
  bool ok = false;

  Loop() {
    hub = std::make_unique<gravcomp::testing::Child>(std::vector<std::string>{GRAVCOMP_HUB_EXE, "--port", "0"});
    const auto line = hub->readLine(5000);
    std::smatch m;
    if (!line || !std::regex_search(*line, m, std::regex(R"(127\.0\.0\.1:(\d+))"))) return;
    const std::string url = "tcpq://127.0.0.1:" + std::string(m[1]);
    controller = std::make_unique<gravcomp::testing::Child>(
        std::vector<std::string>{GRAVCOMP_CONTROLLER_EXE, "--lcm-url", url, "--mode", "pd+dg"},
        gravcomp::testing::Child::Pipe, gravcomp::testing::Child::DevNull);
    if (!controller->readLine(10000)) return;
    lcm = gravcomp::apps::openLcm(url);
    lcm->subscribe("GRAVCOMP_COMMAND", &Loop::onCommand, this);
    ok = true;
  }
  void onCommand(const lcm::ReceiveBuffer* buffer, const std::string&) {
    last.decode(buffer->data, 0, static_cast<int>(buffer->data_size));
  }
  // One plant tick: publish a state, wait for its command. Seconds, or -1 after a 1 s timeout.
  double trip(std::int64_t utime) {
    gravcomp_lcm::lcmt_joint_state state{};
    state.utime = utime;
    state.num_joints = 3;
    for (int i = 0; i < 3; ++i) state.position[i] = gravcomp::raven::home()[i];
    const auto start = std::chrono::steady_clock::now();
    lcm->publish("GRAVCOMP_JOINT_STATE", &state);
    const int fd = lcm->getFileno();
    while (last.state_utime != utime) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 1000) <= 0) return -1;
      lcm->handle();
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

void roundtrip(benchmark::State& bench) {
  static Loop loop;
  if (!loop.ok) {
    bench.SkipWithError("could not start gravcomp-hub and gravcomp-controller");
    return;
  }
  static std::int64_t utime = 0;
  std::vector<double> trips;
  trips.reserve(1 << 16);
  for (auto _ : bench) {
    const double seconds = loop.trip(utime += 1000);
    if (seconds < 0) {
      bench.SkipWithError("no command within 1 s");
      return;
    }
    bench.SetIterationTime(seconds);
    trips.push_back(seconds);
  }
  std::sort(trips.begin(), trips.end());
  const auto at = [&](double q) { return trips[std::min(trips.size() - 1, static_cast<std::size_t>(q * trips.size()))] * 1e9; };
  bench.counters["p50_ns"] = at(0.5);
  bench.counters["p99_ns"] = at(0.99);
  bench.counters["p999_ns"] = at(0.999);
  bench.counters["goal_ns"] = 1e6;
}
BENCHMARK(roundtrip)->Name("roundtrip/plant->controller->plant")->UseManualTime()->Iterations(1000);
}  // namespace

BENCHMARK_MAIN();
