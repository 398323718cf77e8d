// gravcomp-hub as a separate process, with real LCM 1.3.1 clients (tcpq://127.0.0.1:PORT) and raw
// sockets that speak the wire protocol directly; openLcm() with and without a hub.
#include "lcm_test_util.hpp"

#include <gravcomp_lcm/channels.hpp>
#include "lcm_common.hpp"
#include "tcpq_protocol.hpp"

#include <gravcomp_lcm/lcmt_accelerometer.hpp>
#include <gravcomp_lcm/lcmt_joint_state.hpp>
#include <gravcomp_lcm/lcmt_torque_command.hpp>

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

namespace {

using namespace gravcomp::testing;
namespace ch = gravcomp::channels;
namespace tcpq = gravcomp::tcpq;
using gravcomp::apps::openLcm;

// ---- a client speaking the tcpq protocol by hand ----------------------------------------------------

class RawClient {
 public:
  explicit RawClient(int port, const char* host = "127.0.0.1") {
    fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<std::uint16_t>(port));
    inet_pton(AF_INET, host, &sa.sin_addr);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
      error_ = errno;
      close(fd_);
      fd_ = -1;
    }
  }
  ~RawClient() {
    if (fd_ >= 0) close(fd_);
  }
  bool connected() const { return fd_ >= 0; }
  int error() const { return error_; }

  void word(std::uint32_t v) {
    const std::uint32_t n = htonl(v);
    bytes(std::string(reinterpret_cast<const char*>(&n), 4));
  }
  void bytes(const std::string& b) {
    if (fd_ >= 0) {
      ASSERT_EQ(send(fd_, b.data(), b.size(), MSG_NOSIGNAL), static_cast<ssize_t>(b.size()));
    }
  }
  void handshake() {
    word(tcpq::MAGIC_CLIENT);
    word(tcpq::VERSION);
  }
  void subscribe(const std::string& re) {
    word(tcpq::MESSAGE_TYPE_SUBSCRIBE);
    word(static_cast<std::uint32_t>(re.size()));
    bytes(re);
  }
  void unsubscribe(const std::string& re) {
    word(tcpq::MESSAGE_TYPE_UNSUBSCRIBE);
    word(static_cast<std::uint32_t>(re.size()));
    bytes(re);
  }
  void publish(const std::string& channel, const std::string& data) {
    word(tcpq::MESSAGE_TYPE_PUBLISH);
    word(static_cast<std::uint32_t>(channel.size()));
    bytes(channel);
    word(static_cast<std::uint32_t>(data.size()));
    bytes(data);
  }

  // Exactly n bytes, or fewer if the peer closed / timeoutMs passed.
  std::string read(std::size_t n, int timeoutMs = 2000) {
    std::string out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (out.size() < n) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char buf[4096];
      const ssize_t r = recv(fd_, buf, std::min(sizeof buf, n - out.size()), 0);
      if (r <= 0) break;
      out.append(buf, static_cast<std::size_t>(r));
    }
    return out;
  }
  std::uint32_t readWord() {
    const std::string w = read(4);
    if (w.size() != 4) return 0xFFFFFFFFu;
    std::uint32_t v;
    std::memcpy(&v, w.data(), 4);
    return ntohl(v);
  }
  // One hub -> client frame: {channel, data}; empty channel if none arrived.
  std::pair<std::string, std::string> readFrame(int timeoutMs = 2000) {
    const std::string head = read(8, timeoutMs);
    if (head.size() != 8) return {};
    std::uint32_t type, len;
    std::memcpy(&type, head.data(), 4);
    std::memcpy(&len, head.data() + 4, 4);
    EXPECT_EQ(ntohl(type), tcpq::MESSAGE_TYPE_PUBLISH);
    std::string channel = read(ntohl(len));
    const std::uint32_t dataLen = readWord();
    return {channel, read(dataLen)};
  }
  // True if the hub closed the connection within timeoutMs.
  bool closedByPeer(int timeoutMs) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeoutMs) <= 0) return false;
    char c;
    return recv(fd_, &c, 1, MSG_DONTWAIT) <= 0;
  }
  // An abrupt end: RST instead of FIN, whatever is unread or unsent.
  void reset() {
    linger l{1, 0};
    setsockopt(fd_, SOL_SOCKET, SO_LINGER, &l, sizeof l);
    close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
  int error_ = 0;
};

gravcomp_lcm::lcmt_joint_state jointState(std::int64_t utime) {
  gravcomp_lcm::lcmt_joint_state m{};
  m.utime = utime;
  m.num_joints = 3;
  for (int i = 0; i < 3; ++i) m.position[i] = 0.1 * static_cast<double>(utime) + i;
  return m;
}

template <class T>
T decodeAs(const Received& r) {
  T m{};
  EXPECT_EQ(m.decode(r.data.data(), 0, static_cast<int>(r.data.size())), static_cast<int>(r.data.size()));
  return m;
}

std::vector<std::string> channelsOf(const Recorder& rec) {
  std::vector<std::string> c;
  for (const auto& r : rec.got)
    if (r.channel.rfind("TEST_SYNC_", 0) != 0) c.push_back(r.channel);
  return c;
}

// ---- the process ---------------------------------------------------------------------------------------

TEST(Hub, PrintsListeningLineAndStopsOnSignals) {
  for (int sig : {SIGINT, SIGTERM}) {
    HubProcess hub = startHub();
    ASSERT_GT(hub.port, 0) << "listening line: \"" << hub.listening << "\"";
    RawClient c(hub.port);
    ASSERT_TRUE(c.connected());
    EXPECT_EQ(hub.child->signalAndWait(sig, 3000), 0) << "signal " << sig;
    EXPECT_EQ(hub.child->readAll(500), "") << "only the listening line on stdout";
  }
}

TEST(Hub, HandshakeFramingAndSubscriptions) {
  HubProcess hub = startHub();
  ASSERT_GT(hub.port, 0);
  RawClient a(hub.port), b(hub.port);
  ASSERT_TRUE(a.connected() && b.connected());
  // The hub speaks first: magic and version, big-endian.
  EXPECT_EQ(a.readWord(), tcpq::MAGIC_SERVER);
  EXPECT_EQ(a.readWord(), tcpq::VERSION);
  EXPECT_EQ(b.readWord(), tcpq::MAGIC_SERVER);
  EXPECT_EQ(b.readWord(), tcpq::VERSION);
  a.handshake();
  b.handshake();
  // Overlapping subscriptions: a matching message still arrives once. The regex must match the
  // whole channel name.
  a.subscribe("A.*");
  a.subscribe(".*B");
  a.subscribe("SYNC_A");
  a.publish("SYNC_A", "x");  // the echo proves the subscriptions are in place
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("SYNC_A"), std::string("x")));
  const std::string binary("\0\x01\xff\n", 4);
  b.publish("AB", "payload-1");
  b.publish("BA", "matches neither");
  b.publish("AXB", binary);
  b.publish("XAB", "matches .*B");
  b.publish("A", "");
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("AB"), std::string("payload-1")));
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("AXB"), binary));
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("XAB"), std::string("matches .*B")));
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("A"), std::string()));
  EXPECT_EQ(a.read(1, 100), "") << "nothing else";
  EXPECT_EQ(b.read(1, 50), "") << "b subscribed to nothing";

  // Unsubscribe removes one subscription with that exact regex string.
  a.unsubscribe("A.*");
  a.subscribe("X");
  a.subscribe("X");
  a.unsubscribe("X");
  a.publish("SYNC_A", "y");
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("SYNC_A"), std::string("y")));
  b.publish("AC", "gone");
  b.publish("X", "one X subscription left");
  b.publish("AB", "still .*B");
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("X"), std::string("one X subscription left")));
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("AB"), std::string("still .*B")));
  EXPECT_EQ(a.read(1, 100), "");

  // A large message, written in pieces.
  const std::string big(3 << 20, 'z');
  a.subscribe("BIG");
  a.publish("SYNC_A", "z");
  EXPECT_EQ(a.readFrame().first, "SYNC_A");
  b.publish("BIG", big);
  EXPECT_EQ(a.readFrame(5000), std::make_pair(std::string("BIG"), big));

  // Not an LCM client, or an unknown request: the hub hangs up on that client only.
  RawClient bad(hub.port);
  EXPECT_EQ(bad.read(8).size(), 8u);
  bad.word(0xdeadbeef);
  bad.word(tcpq::VERSION);
  EXPECT_TRUE(bad.closedByPeer(2000));
  RawClient odd(hub.port);
  EXPECT_EQ(odd.read(8).size(), 8u);
  odd.handshake();
  odd.word(7);
  odd.word(0);
  EXPECT_TRUE(odd.closedByPeer(2000));
  b.publish("AB", "after the bad ones");
  EXPECT_EQ(a.readFrame(), std::make_pair(std::string("AB"), std::string("after the bad ones")));
  EXPECT_TRUE(hub.child->running());
}

// The median of `trips` round trips of 64 bytes between two TCP_NODELAY loopback sockets of this
// process (a thread echoes): what loopback and the scheduler cost right now, with no hub.
double loopbackEchoMedianMs(int trips) {
  const int listener = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof sa;
  if (bind(listener, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 || listen(listener, 1) != 0 ||
      getsockname(listener, reinterpret_cast<sockaddr*>(&sa), &len) != 0) {
    close(listener);
    return 1e9;
  }
  const int one = 1;
  const int client = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (connect(client, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) trips = 0;
  const int server = trips > 0 ? accept(listener, nullptr, nullptr) : -1;
  setsockopt(server, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  char buf[64] = {};
  std::thread echo([&] {
    for (int k = 0; k < trips; ++k)
      if (recv(server, buf, sizeof buf, MSG_WAITALL) != sizeof buf || send(server, buf, sizeof buf, MSG_NOSIGNAL) != sizeof buf) break;
  });
  std::vector<double> ms;
  char back[64];
  for (int k = 0; k < trips; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    if (send(client, back, sizeof back, MSG_NOSIGNAL) != sizeof back || recv(client, back, sizeof back, MSG_WAITALL) != sizeof back) break;
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  shutdown(client, SHUT_RDWR);
  echo.join();
  for (int fd : {client, server, listener}) close(fd);
  std::sort(ms.begin(), ms.end());
  return ms.size() == static_cast<std::size_t>(trips) && trips > 0 ? ms[ms.size() / 2] : 1e9;
}

TEST(Hub, TwoLcmClientsExchangeBothWays) {
  HubProcess hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto plant = openLcm(hub.url());
  auto controller = openLcm(hub.url());
  for (lcm::LCM* l : {plant.get(), controller.get()}) {
    int nodelay = 0;
    socklen_t len = sizeof nodelay;
    ASSERT_EQ(getsockopt(l->getFileno(), IPPROTO_TCP, TCP_NODELAY, &nodelay, &len), 0);
    EXPECT_EQ(nodelay, 1) << "openLcm sets TCP_NODELAY";
  }
  Recorder atPlant, atController;
  plant->subscribe(ch::GRAVCOMP_COMMAND, &Recorder::onMessage, &atPlant);
  controller->subscribe(ch::GRAVCOMP_JOINT_STATE, &Recorder::onMessage, &atController);
  ASSERT_TRUE(syncWithHub(*plant));
  ASSERT_TRUE(syncWithHub(*controller));
  // Lockstep, as the apps run: state -> command -> state ...
  std::vector<double> roundTripMs;
  for (int k = 1; k <= 30; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto state = jointState(k);
    ASSERT_EQ(plant->publish(ch::GRAVCOMP_JOINT_STATE, &state), 0);
    ASSERT_TRUE(pumpUntil(*controller, [&] { return atController.got.size() == static_cast<std::size_t>(k); }));
    const auto got = decodeAs<gravcomp_lcm::lcmt_joint_state>(atController.got.back());
    EXPECT_EQ(got.utime, k);
    EXPECT_EQ(got.position[2], state.position[2]);
    gravcomp_lcm::lcmt_torque_command cmd{};
    cmd.utime = 1000 + k;
    cmd.state_utime = got.utime;
    cmd.num_joints = 3;
    cmd.torque[1] = -0.5 * k;
    ASSERT_EQ(controller->publish(ch::GRAVCOMP_COMMAND, &cmd), 0);
    ASSERT_TRUE(pumpUntil(*plant, [&] { return atPlant.got.size() == static_cast<std::size_t>(k); }));
    const auto back = decodeAs<gravcomp_lcm::lcmt_torque_command>(atPlant.got.back());
    EXPECT_EQ(back.state_utime, k);
    EXPECT_EQ(back.torque[1], -0.5 * k);
    roundTripMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_EQ(channelsOf(atPlant), std::vector<std::string>(30, ch::GRAVCOMP_COMMAND));
  EXPECT_EQ(channelsOf(atController), std::vector<std::string>(30, ch::GRAVCOMP_JOINT_STATE));
  std::sort(roundTripMs.begin(), roundTripMs.end());
  // Nagle + delayed ACK would make this ~80 ms (two hops at ~40 ms, the kernel's delayed-ACK
  // timer, however fast the machine); with TCP_NODELAY it is four loopback hops, ~0.2 ms. The
  // bound: four of this machine's loopback round trips, measured now, plus 10 ms for the
  // scheduler of a loaded machine, still far below one delayed ACK.
  const double loopback = loopbackEchoMedianMs(30);
  ASSERT_LT(loopback, 1e9) << "the loopback echo failed";
  EXPECT_LT(roundTripMs[roundTripMs.size() / 2], 4 * loopback + 10.0) << "median round trip in ms; a loopback echo " << loopback;
}

TEST(Hub, SubscriptionRegexFilteringAndEcho) {
  HubProcess hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto a = openLcm(hub.url());
  auto b = openLcm(hub.url());
  Recorder atA, atB;
  a->subscribe("GRAVCOMP_(ACCEL|GYRO)", &Recorder::onMessage, &atA);
  lcm::Subscription* status = a->subscribe("GRAVCOMP_S.*", &Recorder::onMessage, &atA);
  a->subscribe("END", &Recorder::onMessage, &atA);
  b->subscribe(ch::GRAVCOMP_ACCEL, &Recorder::onMessage, &atB);  // b hears its own messages too
  b->subscribe("END", &Recorder::onMessage, &atB);
  ASSERT_TRUE(syncWithHub(*a));
  ASSERT_TRUE(syncWithHub(*b));
  const std::uint8_t payload[] = {1, 2, 3};
  for (const char* c : {"GRAVCOMP_ACCEL", "GRAVCOMP_ACCEL_RAW", "GRAVCOMP_JOINT_STATE", "GRAVCOMP_GYRO",
                        "GRAVCOMP_STATUS", "XGRAVCOMP_ACCEL", "gravcomp_accel", "END"})
    ASSERT_EQ(b->publish(c, payload, sizeof payload), 0);
  ASSERT_TRUE(pumpUntil(*a, [&] { return atA.count("END") == 1; }));
  ASSERT_TRUE(pumpUntil(*b, [&] { return atB.count("END") == 1; }));
  pumpFor(*a, 50);
  EXPECT_EQ(channelsOf(atA), (std::vector<std::string>{"GRAVCOMP_ACCEL", "GRAVCOMP_GYRO", "GRAVCOMP_STATUS", "END"}));
  EXPECT_EQ(channelsOf(atB), (std::vector<std::string>{"GRAVCOMP_ACCEL", "END"}));

  a->unsubscribe(status);
  ASSERT_TRUE(syncWithHub(*a));
  atA.got.clear();
  for (const char* c : {"GRAVCOMP_STATUS", "GRAVCOMP_GYRO", "END"}) ASSERT_EQ(b->publish(c, payload, sizeof payload), 0);
  ASSERT_TRUE(pumpUntil(*a, [&] { return atA.count("END") == 1; }));
  EXPECT_EQ(channelsOf(atA), (std::vector<std::string>{"GRAVCOMP_GYRO", "END"}));
}

TEST(Hub, ManyClients) {
  HubProcess hub = startHub();
  ASSERT_GT(hub.port, 0);
  constexpr int n = 12;
  std::vector<std::unique_ptr<lcm::LCM>> clients;
  std::vector<Recorder> recs(n);
  for (int i = 0; i < n; ++i) {
    clients.push_back(openLcm(hub.url()));
    clients[i]->subscribe("C_" + std::to_string(i), &Recorder::onMessage, &recs[i]);
    clients[i]->subscribe("ALL", &Recorder::onMessage, &recs[i]);
    ASSERT_TRUE(syncWithHub(*clients[i]));
  }
  const std::uint8_t x = 7;
  for (int i = 0; i < n; ++i) clients[(i + 1) % n]->publish("C_" + std::to_string(i), &x, 1);
  clients[0]->publish("ALL", &x, 1);
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(pumpUntil(*clients[i], [&] { return channelsOf(recs[i]).size() == 2; })) << "client " << i;
    pumpFor(*clients[i], 5);
    auto got = channelsOf(recs[i]);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, (std::vector<std::string>{"ALL", "C_" + std::to_string(i)}));
  }
}

TEST(Hub, AbruptDisconnectsDoNotHurtOthers) {
  HubProcess hub = startHub({"--verbose"}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  // A real LCM client (lcm-logger) killed with SIGKILL while subscribed to everything.
  if (std::string(LCM_LOGGER_EXE).size() > 0) {
    Child logger({LCM_LOGGER_EXE, "--lcm-url=" + hub.url(), "-f", "-q", "/dev/null"}, Child::DevNull, Child::DevNull);
    ASSERT_TRUE(logger.started());
    ASSERT_TRUE(hub.child->waitForErr("subscribed to \".*\"", 5000));
    EXPECT_EQ(logger.signalAndWait(SIGKILL, 2000), 128 + SIGKILL);
  }
  auto a = openLcm(hub.url());
  auto b = openLcm(hub.url());
  Recorder atA;
  a->subscribe(ch::GRAVCOMP_JOINT_STATE, &Recorder::onMessage, &atA);
  ASSERT_TRUE(syncWithHub(*a));
  // A raw client that subscribes to everything and never reads (the hub must queue for it without
  // stalling anyone), then resets the connection.
  RawClient sink(hub.port);
  ASSERT_TRUE(sink.connected());
  sink.handshake();
  sink.subscribe(".*");
  // A raw client that dies in the middle of a publish.
  RawClient half(hub.port);
  ASSERT_TRUE(half.connected());
  half.handshake();
  half.word(tcpq::MESSAGE_TYPE_PUBLISH);
  half.word(20);
  half.bytes("GRAVCOMP_JOINT");
  ASSERT_TRUE(syncWithHub(*b));

  const std::vector<std::uint8_t> bulk(1 << 20, 0x5A);  // far more than the sink's socket buffers
  for (int k = 0; k < 400; ++k) {
    const auto s = jointState(k);
    ASSERT_EQ(b->publish(ch::GRAVCOMP_JOINT_STATE, &s), 0);
    if (k % 50 == 0) {
      ASSERT_EQ(b->publish("BULK", bulk.data(), static_cast<unsigned>(bulk.size())), 0);
    }
    if (k == 100) half.reset();
    if (k % 20 == 0) a->handleTimeout(0);
  }
  ASSERT_TRUE(pumpUntil(*a, [&] { return atA.got.size() == 400; }, 5000)) << atA.got.size();
  sink.reset();
  // Everyone left still talks; new clients are welcome.
  for (int k = 400; k < 410; ++k) {
    const auto s = jointState(k);
    ASSERT_EQ(b->publish(ch::GRAVCOMP_JOINT_STATE, &s), 0);
  }
  ASSERT_TRUE(pumpUntil(*a, [&] { return atA.got.size() == 410; }));
  for (std::size_t k = 0; k < atA.got.size(); ++k)
    EXPECT_EQ(decodeAs<gravcomp_lcm::lcmt_joint_state>(atA.got[k]).utime, static_cast<std::int64_t>(k));
  auto c = openLcm(hub.url());
  EXPECT_TRUE(syncWithHub(*c));
  EXPECT_TRUE(hub.child->running());
}

// ---- loopback only -------------------------------------------------------------------------------------

// Local address of the LISTEN socket on `port`, from /proc/net/tcp ("0100007F" is 127.0.0.1).
std::string listenAddressHex(int port) {
  std::ifstream f("/proc/net/tcp");
  std::string line;
  char want[8];
  std::snprintf(want, sizeof want, "%04X", port);
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::istringstream in(line);
    std::string slot, local, remote, state;
    in >> slot >> local >> remote >> state;
    if (state == "0A" && local.size() == 13 && local.substr(9) == want) return local.substr(0, 8);
  }
  return "";
}

TEST(Hub, ListensOnlyOnLoopback) {
  HubProcess hub = startHub();
  ASSERT_GT(hub.port, 0);
  EXPECT_EQ(hub.listening, "gravcomp-hub listening on 127.0.0.1:" + std::to_string(hub.port));
  EXPECT_EQ(listenAddressHex(hub.port), "0100007F");
  // 127.0.0.2 (on every Linux machine: all of 127/8 is local) and every non-loopback IPv4 address
  // of this machine: the port is closed there, as it would not be for a hub bound to every address.
  std::vector<std::string> others = {"127.0.0.2"};
  ifaddrs* ifs = nullptr;
  ASSERT_EQ(getifaddrs(&ifs), 0);
  for (ifaddrs* i = ifs; i; i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    char addr[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(i->ifa_addr)->sin_addr, addr, sizeof addr);
    if (std::string(addr).rfind("127.", 0) != 0) others.push_back(addr);
  }
  freeifaddrs(ifs);
  int tried = 0;
  for (const std::string& addr : others) {
    RawClient c(hub.port, addr.c_str());  // local: the kernel answers it without touching the network
    EXPECT_FALSE(c.connected()) << "the hub answers on " << addr;
    EXPECT_EQ(c.error(), ECONNREFUSED) << addr;
    ++tried;
  }
  RawClient local(hub.port);
  EXPECT_TRUE(local.connected());
  std::printf("addresses other than 127.0.0.1 tried: %d\n", tried);
}

TEST(Hub, BadArgumentsAndPortInUseExitWith2) {
  HubProcess first = startHub();
  ASSERT_GT(first.port, 0);
  const std::vector<std::vector<std::string>> bad = {
      {"--bind", "0.0.0.0"},      {"--bind", "192.0.2.1"}, {"--port", "70000"}, {"--port", "x1"},
      {"--bogus"},                {},                      {"--bind"},          {"--port", std::to_string(first.port)},
      {"--bind", "not.an.address"}};
  for (const auto& extra : bad) {
    std::vector<std::string> args = {GRAVCOMP_HUB_EXE};
    if (!extra.empty() && extra[0] != "--port") {
      args.push_back("--port");
      args.push_back("0");
    }
    args.insert(args.end(), extra.begin(), extra.end());
    Child c(args, Child::Pipe, Child::Pipe);
    std::string what;
    for (const auto& a : extra) what += a + " ";
    EXPECT_EQ(c.wait(3000), 2) << what;
    const auto line = c.readErrLine(1000);
    ASSERT_TRUE(line.has_value()) << what;
    EXPECT_EQ(line->rfind("gravcomp-hub: ", 0), 0u) << *line;
    EXPECT_FALSE(c.readErrLine(200).has_value()) << "one line only: " << what;
    EXPECT_EQ(c.readAll(200), "") << what;
    if (extra.size() == 2 && extra[0] == "--port" && extra[1] == std::to_string(first.port)) {
      EXPECT_NE(line->find("in use"), std::string::npos) << *line;
    }
    if (extra.size() == 2 && extra[1] == "0.0.0.0") {
      EXPECT_NE(line->find("--allow-remote"), std::string::npos) << *line;
    }
  }
  EXPECT_TRUE(first.child->running());
}

// ---- openLcm ---------------------------------------------------------------------------------------------

TEST(OpenLcm, NoHubThrowsOneLineMessage) {
  // A port that is bound but not listening: connecting is refused, and nobody else can take it.
  const int holder = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(holder, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
  socklen_t len = sizeof sa;
  getsockname(holder, reinterpret_cast<sockaddr*>(&sa), &len);
  const std::string url = "tcpq://127.0.0.1:" + std::to_string(ntohs(sa.sin_port));
  try {
    openLcm(url);
    ADD_FAILURE() << "openLcm did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot reach the LCM hub at " + url + ": is gravcomp-hub running?");
  }
  close(holder);
}

TEST(OpenLcm, EmptyUrlIsRefusedMemqWorks) {
  EXPECT_THROW(openLcm(""), std::runtime_error);
  auto l = openLcm("memq://");
  ASSERT_TRUE(l);
  Recorder rec;
  l->subscribe("X", &Recorder::onMessage, &rec);
  const std::uint8_t b = 1;
  l->publish("X", &b, 1);
  EXPECT_TRUE(pumpUntil(*l, [&] { return rec.got.size() == 1; }));
  // utimeNow() is wall-clock microseconds since the epoch: bracketed by two readings of it.
  const auto wallMicros = [] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  };
  const std::int64_t before = wallMicros(), t0 = gravcomp::apps::utimeNow(), after = wallMicros();
  EXPECT_LE(before, t0);
  EXPECT_LE(t0, after);
}

}  // namespace
