// The hub under attack, as separate processes on loopback: a subscription that makes backtracking
// matchers hang, a thousand clients that subscribe to a 1 kHz stream and never read, a fanned-out
// flood and a log flood (hub_attacks.hpp). A live client's round trips stay what they were before
// the attack, and SIGTERM always stops the hub.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hub_attacks.hpp"
#include "hub_process.hpp"

namespace {
using gravcomp::testing::Child;
using gravcomp::testing::livePinger;
using gravcomp::testing::percentile;
using gravcomp::testing::pingRoundTrips;
using gravcomp::testing::startHub;

// What an attack may cost a live client, judged against the same client's round trips through the
// same hub just before the attack: a median at most 3x that one's plus 20 ms. A hub the attack
// stalls shows tens of ms (one that blocked on slow clients: a median of 72 ms). A healthy hub
// still shares the 2 cores with the attacking processes: with two CPU hogs beside a parallel
// suite it showed a median of 2.8 ms against 0.05 ms before, so the margin is in absolute ms.
// Higher percentiles are the scheduler's more than the hub's (p90 of 10-30 ms under load), so they
// and the worst case are the benchmark's (bench/hub_attack_bench.cpp), not a test's.
void expectUnharmed(const std::vector<double>& before, const std::vector<double>& during) {
  const double median_before = percentile(before, 0.5), median = percentile(during, 0.5);
  std::printf("live round trips: median %.3f ms (before the attack %.3f ms), p90 %.3f ms, worst %.3f ms\n", median, median_before,
              percentile(during, 0.9), percentile(during, 1.0));
  EXPECT_LE(median, 3 * median_before + 20.0) << "median round trip in ms, before the attack " << median_before;
}

// SIGTERM stops the hub; the bound only catches a hub that never looks at it (a hang), not speed.
void expectSigtermStops(Child& hub) { EXPECT_EQ(hub.signalAndWait(SIGTERM, 5000), 0) << "SIGTERM stops it"; }

TEST(HubUnderAttack, ABacktrackingSubscriptionStallsNothing) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto pinger = livePinger(hub.port);
  const std::vector<double> before = pingRoundTrips(*pinger, 200);
  ASSERT_EQ(before.size(), 200u) << "the hub relays nothing";
  gravcomp::testing::BacktrackingSubscriptions attack(hub.port);
  ASSERT_TRUE(attack.attacker.ok());
  const std::vector<double> during = pingRoundTrips(*pinger, 200);
  ASSERT_EQ(during.size(), 200u) << "the hub stopped relaying";
  expectUnharmed(before, during);
  expectSigtermStops(*hub.child);
}

TEST(HubUnderAttack, AThousandClientsThatNeverReadCostALiveClientNothing) {
  // Descriptors: a thousand here and a thousand in the hub (it raises its own limit).
  const rlim_t limit = gravcomp::testing::raiseDescriptorLimit();
  if (limit < 1100) GTEST_SKIP() << "this machine allows only " << limit << " descriptors; the attack needs 1100";
  auto hub = startHub({"--client-queue", "65536"}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  auto pinger = livePinger(hub.port);
  const std::vector<double> before = pingRoundTrips(*pinger, 300);
  ASSERT_EQ(before.size(), 300u) << "the hub relays nothing";
  gravcomp::testing::SilentSubscribersOfAStream attack(hub.port, 1000);
  ASSERT_EQ(attack.connected(), 1000);
  const std::vector<double> during = pingRoundTrips(*pinger, 1000);
  ASSERT_EQ(during.size(), 1000u) << "the hub stopped relaying";
  expectUnharmed(before, during);
  EXPECT_TRUE(hub.child->waitForErr("not keeping up", 3000)) << "the hub says it dropped their messages";
  expectSigtermStops(*hub.child);
}

// A live client's round trips through the hub on `port`, `before` of them before the attack and
// `during` while it lasts: the attack (an Attack(port)) must leave them unharmed.
template <class Attack>
void expectAttackHarmless(int port, std::size_t before_count, std::size_t during_count) {
  auto pinger = livePinger(port);
  const std::vector<double> before = pingRoundTrips(*pinger, static_cast<int>(before_count));
  ASSERT_EQ(before.size(), before_count) << "the hub relays nothing";
  Attack attack(port);
  const std::vector<double> during = pingRoundTrips(*pinger, static_cast<int>(during_count));
  ASSERT_EQ(during.size(), during_count) << "the hub stopped relaying";
  expectUnharmed(before, during);
}

TEST(HubUnderAttack, AFloodOfTinyPublishesFannedOutStallsNothing) {
  auto hub = startHub({}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  expectAttackHarmless<gravcomp::testing::FannedOutFlood>(hub.port, 300, 500);
  expectSigtermStops(*hub.child);
}

TEST(HubUnderAttack, ALogFloodIntoAStderrNobodyReadsStallsNothing) {
  auto hub = startHub({}, Child::Pipe);  // its stderr: a pipe this test never reads
  ASSERT_GT(hub.port, 0);
  expectAttackHarmless<gravcomp::testing::LogFlood>(hub.port, 300, 300);
  expectSigtermStops(*hub.child);
}
}  // namespace
