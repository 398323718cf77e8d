// The hub under attack: a live client's round trips through gravcomp-hub before and during each
// attack of test/lcm/hub_attacks.hpp, with their absolute worst case. The stress test compares
// medians with the same run's baseline; the absolute numbers, which depend on the machine and its
// load, are reported here. Each case is one run, whatever --benchmark_repetitions says.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "hub_attacks.hpp"
#include "hub_process.hpp"

namespace {
using namespace gravcomp::testing;

enum class Attack { Backtracking, ThousandSilentClients, FannedOutFlood, LogFlood };

constexpr int kBaselineTrips = 300;
constexpr int kAttackTrips = 1000;

// Starts the attack on the hub at `port`; it lasts as long as the returned object.
std::shared_ptr<void> start(Attack attack, int port) {
  switch (attack) {
    case Attack::Backtracking: return std::make_shared<BacktrackingSubscriptions>(port);
    case Attack::ThousandSilentClients: return std::make_shared<SilentSubscribersOfAStream>(port, 1000);
    case Attack::FannedOutFlood: return std::make_shared<FannedOutFlood>(port);
    case Attack::LogFlood: return std::make_shared<LogFlood>(port);
  }
  return nullptr;
}

void hubUnderAttack(benchmark::State& bench, Attack attack) {
  if (attack == Attack::ThousandSilentClients && raiseDescriptorLimit() < 1100) {
    bench.SkipWithError("fewer than 1100 descriptors allowed");
    return;
  }
  std::vector<double> before, during;
  for (auto _ : bench) {
    auto hub = startHub({"--client-queue", "65536"}, Child::DevNull);
    if (hub.port <= 0) {
      bench.SkipWithError("the hub did not start");
      return;
    }
    auto pinger = livePinger(hub.port);
    before = pingRoundTrips(*pinger, kBaselineTrips);
    const auto running = start(attack, hub.port);
    during = pingRoundTrips(*pinger, kAttackTrips);
    double total_ms = 0;
    for (double ms : during) total_ms += ms;
    bench.SetIterationTime(total_ms * 1e-3);
    hub.child->signalAndWait(SIGTERM, 5000);
  }
  if (during.size() != static_cast<std::size_t>(kAttackTrips)) {
    bench.SkipWithError("the hub stopped relaying during the attack");
    return;
  }
  bench.counters["baseline_p50_us"] = 1e3 * percentile(before, 0.5);
  bench.counters["baseline_max_us"] = 1e3 * percentile(before, 1.0);
  bench.counters["p50_us"] = 1e3 * percentile(during, 0.5);
  bench.counters["p99_us"] = 1e3 * percentile(during, 0.99);
  bench.counters["p999_us"] = 1e3 * percentile(during, 0.999);
  bench.counters["max_us"] = 1e3 * percentile(during, 1.0);
}
}  // namespace

BENCHMARK_CAPTURE(hubUnderAttack, backtracking, Attack::Backtracking)
    ->Name("hub/backtracking_subscriptions")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(hubUnderAttack, silent, Attack::ThousandSilentClients)
    ->Name("hub/thousand_silent_clients")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(hubUnderAttack, fanned_out, Attack::FannedOutFlood)
    ->Name("hub/fanned_out_flood")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(hubUnderAttack, log_flood, Attack::LogFlood)
    ->Name("hub/log_flood")->Iterations(1)->Repetitions(1)->UseManualTime();

BENCHMARK_MAIN();
