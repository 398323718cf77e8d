// Attacks on gravcomp-hub and a live client's round trips through them, shared by the stress test
// (which compares the round trips with the same client's before the attack) and the benchmark
// (which reports their worst case). Separate sockets on loopback; no gtest here.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tcpq_protocol.hpp"

namespace gravcomp::testing {

// A tcpq client on a raw socket: it speaks the protocol and reads only when asked to.
class RawClient {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RawClient(int port, int receive_buffer = 0) {
    fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) return;
    if (receive_buffer > 0) setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    const int one = 1;
    setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    sockaddr_in sin{};
    sin.sin_family = AF_INET;
    sin.sin_port = htons(static_cast<std::uint16_t>(port));
    sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&sin), sizeof sin) != 0) {
      close(fd_);
      fd_ = -1;
      return;
    }
    std::vector<std::uint8_t> hello;
    putWord(hello, tcpq::MAGIC_CLIENT);
    putWord(hello, tcpq::VERSION);
    send(hello);
  }
  ~RawClient() {
    if (fd_ >= 0) close(fd_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;
  bool ok() const { return fd_ >= 0; }

  void subscribe(const std::string& pattern) {
    std::vector<std::uint8_t> b;
    putWord(b, tcpq::MESSAGE_TYPE_SUBSCRIBE);
    putWord(b, static_cast<std::uint32_t>(pattern.size()));
    b.insert(b.end(), pattern.begin(), pattern.end());
    send(b);
  }
  void publish(const std::string& channel, const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> b;
    putWord(b, tcpq::MESSAGE_TYPE_PUBLISH);
    putWord(b, static_cast<std::uint32_t>(channel.size()));
    b.insert(b.end(), channel.begin(), channel.end());
    putWord(b, static_cast<std::uint32_t>(data.size()));
    b.insert(b.end(), data.begin(), data.end());
    send(b);
  }
  // Reads until `bytes` more bytes arrived or `timeout_ms` passed; false on timeout or close.
  bool receive(std::size_t bytes, int timeout_ms) {
    const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
    std::uint8_t buf[65536];
    while (bytes > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      const ssize_t r = recv(fd_, buf, std::min(bytes, sizeof buf), 0);
      if (r <= 0) return false;
      bytes -= static_cast<std::size_t>(r);
    }
    return true;
  }

 private:
  static void putWord(std::vector<std::uint8_t>& b, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void send(const std::vector<std::uint8_t>& b) {
    std::size_t sent = 0;
    while (sent < b.size()) {
      const ssize_t w = ::send(fd_, b.data() + sent, b.size() - sent, MSG_NOSIGNAL);
      if (w <= 0) return;
      sent += static_cast<std::size_t>(w);
    }
  }
  int fd_ = -1;
};

// The live client: subscribed to PING, so the hub echoes every PING it publishes.
inline std::unique_ptr<RawClient> livePinger(int port) {
  auto client = std::make_unique<RawClient>(port);
  client->receive(8, 2000);  // the hub's handshake
  client->subscribe("PING");
  return client;
}

// Publishes PING `count` times, 1 ms apart, each after the echo of the last: round trips in ms.
// Stops early (with a 2000 ms entry) when an echo does not come.
inline std::vector<double> pingRoundTrips(RawClient& client, int count) {
  using Clock = RawClient::Clock;
  const std::vector<std::uint8_t> payload(64, 7);
  const std::size_t echo = 8 + 4 + 4 + payload.size();  // type, length, "PING", length, data
  std::vector<double> ms;
  for (int k = 0; k < count; ++k) {
    const auto sent = Clock::now();
    client.publish("PING", payload);
    if (!client.receive(echo, 2000)) {
      ms.push_back(2000.0);
      break;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return ms;
}

// The q-quantile (0 = best, 0.5 = median, 1 = worst) of `v`, by rank.
inline double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 1e9 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Raises this process's descriptor limit to its hard limit; returns the soft limit it got.
inline rlim_t raiseDescriptorLimit() {
  rlimit limit{};
  getrlimit(RLIMIT_NOFILE, &limit);
  limit.rlim_cur = limit.rlim_max;
  setrlimit(RLIMIT_NOFILE, &limit);
  getrlimit(RLIMIT_NOFILE, &limit);
  return limit.rlim_cur;
}

// Subscriptions that make a backtracking matcher take exponential time, and channels to match.
struct BacktrackingSubscriptions {
  RawClient attacker;
  explicit BacktrackingSubscriptions(int port) : attacker(port) {
    attacker.subscribe("(a*)*b");
    attacker.subscribe("(a|a)*(a|a)*(a|a)*c");
    attacker.publish(std::string(26, 'a'), {1, 2, 3});
    attacker.publish(std::string(4000, 'a'), {1, 2, 3});
  }
};

// Runs `publish` in a thread from construction to destruction.
class Flood {
 public:
  template <class Publish>
  explicit Flood(Publish publish) : thread_([this, publish]() mutable { publish(done_); }) {}
  ~Flood() {
    done_ = true;
    thread_.join();
  }
  Flood(const Flood&) = delete;
  Flood& operator=(const Flood&) = delete;

 private:
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// `count` clients with small receive buffers subscribed to a 1 kHz stream of 2 KiB messages that
// they never read; returns once every one of their queues in the hub is full (1.5 s of stream).
class SilentSubscribersOfAStream {
 public:
  SilentSubscribersOfAStream(int port, int count) {
    for (int k = 0; k < count; ++k) {
      silent_.push_back(std::make_unique<RawClient>(port, 4096));  // small: the attack, not the kernel, fills up
      if (!silent_.back()->ok()) return;
      silent_.back()->subscribe("FLOOD");
      ++connected_;
    }
    flood_ = std::make_unique<Flood>([port](const std::atomic<bool>& done) {
      RawClient publisher(port);
      const std::vector<std::uint8_t> message(2048, 0x55);
      auto next = RawClient::Clock::now();
      while (!done) {
        publisher.publish("FLOOD", message);
        next += std::chrono::milliseconds(1);
        std::this_thread::sleep_until(next);
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  }
  int connected() const { return connected_; }

 private:
  std::vector<std::unique_ptr<RawClient>> silent_;
  int connected_ = 0;
  std::unique_ptr<Flood> flood_;  // stops before the clients close
};

// 30 clients that subscribe to everything and never read, and one that publishes tiny messages as
// fast as it can; returns after 300 ms of it.
class FannedOutFlood {
 public:
  explicit FannedOutFlood(int port) {
    for (int k = 0; k < 30; ++k) {
      sinks_.push_back(std::make_unique<RawClient>(port, 4096));
      sinks_.back()->subscribe(".*");
    }
    flood_ = std::make_unique<Flood>([port](const std::atomic<bool>& done) {
      RawClient flooder(port);
      const std::vector<std::uint8_t> tiny(12, 1);
      while (!done) flooder.publish("F", tiny);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }

 private:
  std::vector<std::unique_ptr<RawClient>> sinks_;
  std::unique_ptr<Flood> flood_;
};

// 60 clients that each make the hub log 65 lines (64 refused subscriptions, then a disconnection
// for one over the limit), for a hub whose stderr nobody reads.
struct LogFlood {
  std::vector<std::unique_ptr<RawClient>> noisy;
  explicit LogFlood(int port) {
    for (int k = 0; k < 60; ++k) {
      noisy.push_back(std::make_unique<RawClient>(port));
      for (int j = 0; j < 64; ++j) noisy.back()->subscribe("a{2}" + std::to_string(j));
      noisy.back()->subscribe("over the limit");
    }
  }
};

}  // namespace gravcomp::testing
