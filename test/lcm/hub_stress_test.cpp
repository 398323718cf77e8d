// The hub under attack, as separate processes on loopback: a subscription that makes backtracking
// matchers hang, and a thousand clients that subscribe to a 1 kHz stream and never read. A live
// client's round trips stay fast through both, and SIGTERM always stops the hub.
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
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "lcm_test_util.hpp"
#include "tcpq_protocol.hpp"

namespace {
using gravcomp::testing::Child;
using gravcomp::testing::startHub;
using Clock = std::chrono::steady_clock;
namespace tcpq = gravcomp::tcpq;

void putWord(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

// A tcpq client on a raw socket: it speaks the protocol and reads only when asked to.
class RawClient {
 public:
  RawClient(int port, int receive_buffer = 0) {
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

// Publishes PING on `client` and waits for the hub's echo (it subscribes to PING): round trips in ms.
std::vector<double> pingRoundTrips(RawClient& client, int count) {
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

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 1e9 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

RawClient& livePinger(std::unique_ptr<RawClient>& holder, int port) {
  holder = std::make_unique<RawClient>(port);
  holder->receive(8, 2000);  // the hub's handshake
  holder->subscribe("PING");
  return *holder;
}

TEST(HubUnderAttack, ABacktrackingSubscriptionStallsNothing) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  std::unique_ptr<RawClient> live;
  RawClient& pinger = livePinger(live, hub.port);
  RawClient attacker(hub.port);
  ASSERT_TRUE(attacker.ok());
  attacker.subscribe("(a*)*b");
  attacker.subscribe("(a|a)*(a|a)*(a|a)*c");
  attacker.publish(std::string(26, 'a'), {1, 2, 3});
  attacker.publish(std::string(4000, 'a'), {1, 2, 3});
  const std::vector<double> rtt = pingRoundTrips(pinger, 200);
  ASSERT_EQ(rtt.size(), 200u) << "the hub stopped relaying";
  EXPECT_LT(percentile(rtt, 0.5), 2.0);
  EXPECT_LT(percentile(rtt, 1.0), 20.0);
  const auto asked = Clock::now();
  EXPECT_EQ(hub.child->signalAndWait(SIGTERM, 2000), 0) << "SIGTERM stops it";
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - asked).count(), 1.0);
}

TEST(HubUnderAttack, AThousandClientsThatNeverReadCostALiveClientNothing) {
  // Descriptors: a thousand here and a thousand in the hub (it raises its own limit).
  rlimit limit{};
  getrlimit(RLIMIT_NOFILE, &limit);
  limit.rlim_cur = limit.rlim_max;
  setrlimit(RLIMIT_NOFILE, &limit);
  const int slow_count = static_cast<int>(std::min<rlim_t>(1000, limit.rlim_cur > 200 ? limit.rlim_cur - 100 : 100));
  ASSERT_EQ(slow_count, 1000) << "this machine allows only " << limit.rlim_cur << " descriptors";

  auto hub = startHub({"--client-queue", "65536"}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  std::vector<std::unique_ptr<RawClient>> slow;
  for (int k = 0; k < slow_count; ++k) {
    slow.push_back(std::make_unique<RawClient>(hub.port, 4096));  // small buffers: the attack, not the kernel, fills up
    ASSERT_TRUE(slow.back()->ok()) << k;
    slow.back()->subscribe("FLOOD");
  }
  std::atomic<bool> done{false};
  std::thread flood([&] {
    RawClient publisher(hub.port);
    const std::vector<std::uint8_t> message(2048, 0x55);
    auto next = Clock::now();
    while (!done) {
      publisher.publish("FLOOD", message);
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // every slow client's queue full
  std::unique_ptr<RawClient> live;
  RawClient& pinger = livePinger(live, hub.port);
  const std::vector<double> rtt = pingRoundTrips(pinger, 1000);
  done = true;
  flood.join();
  ASSERT_EQ(rtt.size(), 1000u) << "the hub stopped relaying";
  const double median = percentile(rtt, 0.5), worst = percentile(rtt, 1.0);
  std::printf("live round trips with %d clients not reading a 1 kHz stream: median %.3f ms, p99 %.3f ms, worst %.3f ms\n", slow_count, median,
              percentile(rtt, 0.99), worst);
  EXPECT_LT(median, 2.0);
  EXPECT_LT(worst, 20.0);
  EXPECT_TRUE(hub.child->waitForErr("not keeping up", 3000)) << "the hub says it dropped their messages";
  EXPECT_EQ(hub.child->signalAndWait(SIGTERM, 5000), 0);
}
TEST(HubUnderAttack, AFloodOfTinyPublishesFannedOutStallsNothing) {
  auto hub = startHub({}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  std::vector<std::unique_ptr<RawClient>> sinks;
  for (int k = 0; k < 30; ++k) {
    sinks.push_back(std::make_unique<RawClient>(hub.port, 4096));
    sinks.back()->subscribe(".*");  // every message, never read
  }
  std::atomic<bool> done{false};
  std::thread flood([&] {
    RawClient flooder(hub.port);
    const std::vector<std::uint8_t> tiny(12, 1);
    while (!done) flooder.publish("F", tiny);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::unique_ptr<RawClient> live;
  RawClient& pinger = livePinger(live, hub.port);
  const std::vector<double> rtt = pingRoundTrips(pinger, 500);
  done = true;
  flood.join();
  ASSERT_EQ(rtt.size(), 500u);
  std::printf("live round trips through a fanned-out flood: median %.3f ms, worst %.3f ms\n", percentile(rtt, 0.5), percentile(rtt, 1.0));
  EXPECT_LT(percentile(rtt, 0.5), 2.0);
  EXPECT_LT(percentile(rtt, 1.0), 20.0);
  const auto asked = Clock::now();
  EXPECT_EQ(hub.child->signalAndWait(SIGTERM, 2000), 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - asked).count(), 1.0);
}

TEST(HubUnderAttack, ALogFloodIntoAStderrNobodyReadsStallsNothing) {
  auto hub = startHub({}, Child::Pipe);  // its stderr: a pipe this test never reads
  ASSERT_GT(hub.port, 0);
  std::vector<std::unique_ptr<RawClient>> noisy;
  for (int k = 0; k < 60; ++k) {
    noisy.push_back(std::make_unique<RawClient>(hub.port));
    for (int j = 0; j < 64; ++j) noisy.back()->subscribe("a{2}" + std::to_string(j));  // each refused, each a log line
    noisy.back()->subscribe("over the limit");                                      // the 65th: disconnected, a line
  }
  std::unique_ptr<RawClient> live;
  RawClient& pinger = livePinger(live, hub.port);
  const std::vector<double> rtt = pingRoundTrips(pinger, 300);
  ASSERT_EQ(rtt.size(), 300u) << "the hub stopped relaying";
  EXPECT_LT(percentile(rtt, 0.5), 2.0);
  EXPECT_LT(percentile(rtt, 1.0), 20.0);
  EXPECT_EQ(hub.child->signalAndWait(SIGTERM, 2000), 0) << "SIGTERM stops it";
}
}  // namespace
