// Shared pieces of the LCM tests: a gravcomp-hub child on a free port (hub_process.hpp), raw
// message recorders.
#pragma once

#include "hub_process.hpp"

#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace gravcomp::testing {

struct Received {
  std::string channel;
  std::vector<std::uint8_t> data;
};

// Collects raw messages (LCM 1.3.1's C++ API has no lambdas: a handler object).
struct Recorder {
  std::vector<Received> got;
  void onMessage(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    const auto* p = static_cast<const std::uint8_t*>(rb->data);
    got.push_back({channel, std::vector<std::uint8_t>(p, p + rb->data_size)});
  }
  std::size_t count(const std::string& channel) const {
    std::size_t n = 0;
    for (const auto& r : got) n += r.channel == channel;
    return n;
  }
};

// Handles messages on `lcm` until pred() holds or timeoutMs passes; returns pred().
template <class Pred>
bool pumpUntil(lcm::LCM& lcm, Pred pred, int timeoutMs = 3000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    if (lcm.handleTimeout(20) < 0) return pred();
  }
  return true;
}

// A message's bytes, as LCM encodes it.
template <class T>
std::vector<std::uint8_t> bytesOf(const T& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// An LCM log of (channel, bytes) events, 1 ms apart from 1.7e15 us.
inline void writeLog(const std::string& path, const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& events) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "w");
  ASSERT_NE(log, nullptr);
  std::int64_t t = 1'700'000'000'000'000;
  for (const auto& [channel, data] : events) {
    lcm_eventlog_event_t e{};
    e.timestamp = (t += 1000);
    e.channellen = static_cast<std::int32_t>(channel.size());
    e.datalen = static_cast<std::int32_t>(data.size());
    e.channel = const_cast<char*>(channel.c_str());
    e.data = const_cast<std::uint8_t*>(data.data());
    ASSERT_EQ(lcm_eventlog_write_event(log, &e), 0);
  }
  lcm_eventlog_destroy(log);
}

// Handles whatever arrives during `ms` milliseconds.
inline void pumpFor(lcm::LCM& lcm, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) lcm.handleTimeout(5);
}

// Returns once the hub has processed everything `lcm` sent so far (its subscriptions included):
// the hub handles one client's requests in order, so an echo on a private channel proves it.
inline bool syncWithHub(lcm::LCM& lcm) {
  static int counter = 0;
  const std::string channel = "TEST_SYNC_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
  Recorder rec;
  lcm::Subscription* sub = lcm.subscribe(channel, &Recorder::onMessage, &rec);
  const std::uint8_t ping = 42;
  lcm.publish(channel, &ping, 1);
  const bool ok = pumpUntil(lcm, [&] { return rec.count(channel) > 0; });
  lcm.unsubscribe(sub);
  return ok;
}

}  // namespace gravcomp::testing
