// gravcomp-hub: a hub for LCM's tcpq:// transport (replaces LCM's Java lcm.lcm.TCPService).
//
//   gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--verbose]
//
// Listens on 127.0.0.1 by default and refuses non-loopback addresses unless --allow-remote is given.
// Prints "gravcomp-hub listening on ADDR:PORT" (flushed) once it accepts connections; --port 0 picks
// a free port and that line tells which. One thread, poll(), non-blocking sockets with TCP_NODELAY.
// SIGINT/SIGTERM: clean shutdown, exit 0. Bad arguments or an address in use: one line, exit 2.
#include "tcpq_protocol.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <regex>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using gravcomp::tcpq::MAGIC_CLIENT;
using gravcomp::tcpq::MAGIC_SERVER;
using gravcomp::tcpq::MAX_CHANNEL_BYTES;
using gravcomp::tcpq::MAX_DATA_BYTES;
using gravcomp::tcpq::MAX_QUEUED_BYTES;
using gravcomp::tcpq::MESSAGE_TYPE_PUBLISH;
using gravcomp::tcpq::MESSAGE_TYPE_SUBSCRIBE;
using gravcomp::tcpq::MESSAGE_TYPE_UNSUBSCRIBE;
using gravcomp::tcpq::VERSION;

using Frame = std::shared_ptr<const std::vector<std::uint8_t>>;

int g_signalPipe[2] = {-1, -1};
bool g_verbose = false;

void onSignal(int) {
  const int saved = errno;
  const char c = 1;
  [[maybe_unused]] const ssize_t n = write(g_signalPipe[1], &c, 1);
  errno = saved;
}

std::uint32_t readWord(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return ntohl(v);
}

void putWord(std::vector<std::uint8_t>& b, std::uint32_t v) {
  const std::uint32_t n = htonl(v);
  const auto* p = reinterpret_cast<const std::uint8_t*>(&n);
  b.insert(b.end(), p, p + 4);
}

struct Subscription {
  std::string pattern;
  bool valid = false;
  std::regex re;
};

struct Client {
  int fd = -1;
  std::string name;  // "127.0.0.1:54321"
  bool handshaken = false;
  bool dead = false;
  std::vector<std::uint8_t> in;  // received, not yet parsed
  std::deque<Frame> out;         // queued for sending; the first one from outOffset on
  std::size_t outOffset = 0;
  std::uint64_t outBytes = 0;
  std::vector<Subscription> subs;
  std::unordered_map<std::string, bool> matches;  // channel -> any subscription matches (cache)
};

class Hub {
 public:
  explicit Hub(int listenFd) : listenFd_(listenFd) {}

  ~Hub() {
    for (auto& c : clients_) close(c->fd);
    close(listenFd_);
  }

  void run() {
    std::vector<pollfd> fds;
    for (;;) {
      fds.clear();
      fds.push_back({g_signalPipe[0], POLLIN, 0});
      fds.push_back({listenFd_, POLLIN, 0});
      for (auto& c : clients_)
        fds.push_back({c->fd, static_cast<short>(POLLIN | (c->out.empty() ? 0 : POLLOUT)), 0});
      if (poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        std::perror("gravcomp-hub: poll");
        return;
      }
      if (fds[0].revents) return;  // SIGINT or SIGTERM
      // Clients first (their pollfds follow the two fixed ones, in order), then new connections.
      const std::size_t n = clients_.size();
      for (std::size_t i = 0; i < n; ++i) {
        const short ev = fds[i + 2].revents;
        if (ev & (POLLIN | POLLHUP | POLLERR)) receive(*clients_[i]);
      }
      for (auto& c : clients_)
        if (!c->dead && !c->out.empty()) flush(*c);
      if (fds[1].revents & POLLIN) acceptAll();
      removeDead();
    }
  }

 private:
  void acceptAll() {
    for (;;) {
      sockaddr_in peer{};
      socklen_t len = sizeof peer;
      const int fd = accept4(listenFd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED) continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) std::perror("gravcomp-hub: accept");
        return;
      }
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      auto c = std::make_unique<Client>();
      c->fd = fd;
      char addr[INET_ADDRSTRLEN] = "?";
      inet_ntop(AF_INET, &peer.sin_addr, addr, sizeof addr);
      c->name = std::string(addr) + ":" + std::to_string(ntohs(peer.sin_port));
      // Like LCM's hub: the server's magic and version go out at once, before the client's arrive.
      auto hello = std::make_shared<std::vector<std::uint8_t>>();
      putWord(*hello, MAGIC_SERVER);
      putWord(*hello, VERSION);
      enqueue(*c, hello);
      flush(*c);
      if (g_verbose) std::fprintf(stderr, "gravcomp-hub: client %s connected\n", c->name.c_str());
      clients_.push_back(std::move(c));
    }
  }

  void drop(Client& c, const char* why) {
    if (c.dead) return;
    c.dead = true;
    if (g_verbose || std::strcmp(why, "disconnected") != 0)
      std::fprintf(stderr, "gravcomp-hub: client %s %s\n", c.name.c_str(), why);
  }

  void removeDead() {
    for (std::size_t i = 0; i < clients_.size();) {
      if (clients_[i]->dead) {
        close(clients_[i]->fd);
        clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }

  void receive(Client& c) {
    if (c.dead) return;
    std::uint8_t buf[65536];
    for (;;) {
      const ssize_t r = recv(c.fd, buf, sizeof buf, 0);
      if (r > 0) {
        c.in.insert(c.in.end(), buf, buf + r);
        if (static_cast<std::size_t>(r) < sizeof buf) break;
        continue;
      }
      if (r == 0) {
        drop(c, "disconnected");
        break;
      }
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      drop(c, "disconnected");  // ECONNRESET and friends: an abrupt exit
      break;
    }
    // Whatever arrived before a disconnect still counts (a client may publish, then quit).
    parse(c);
  }

  // Consumes every complete request in c.in.
  void parse(Client& c) {
    const std::uint8_t* p = c.in.data();
    std::size_t avail = c.in.size();
    std::size_t used = 0;
    auto have = [&](std::size_t n) { return avail - used >= n; };
    while (true) {
      if (!c.handshaken) {
        if (!have(8)) break;
        const std::uint32_t magic = readWord(p + used);
        if (magic != MAGIC_CLIENT) {
          drop(c, "sent a bad handshake (not an LCM tcpq client)");
          break;
        }
        used += 8;  // magic and the client's protocol version (LCM's hub ignores the version too)
        c.handshaken = true;
        continue;
      }
      if (!have(8)) break;
      const std::uint32_t type = readWord(p + used);
      const std::uint32_t channelLen = readWord(p + used + 4);
      if (type != MESSAGE_TYPE_PUBLISH && type != MESSAGE_TYPE_SUBSCRIBE && type != MESSAGE_TYPE_UNSUBSCRIBE) {
        drop(c, ("sent an unknown message type " + std::to_string(type)).c_str());
        break;
      }
      if (channelLen > MAX_CHANNEL_BYTES) {
        drop(c, ("sent a channel name of " + std::to_string(channelLen) + " bytes").c_str());
        break;
      }
      if (type == MESSAGE_TYPE_PUBLISH) {
        if (!have(8 + channelLen + 4)) break;
        const std::uint32_t dataLen = readWord(p + used + 8 + channelLen);
        if (dataLen > MAX_DATA_BYTES) {
          drop(c, ("published a message of " + std::to_string(dataLen) + " bytes").c_str());
          break;
        }
        const std::size_t total = 8 + std::size_t{channelLen} + 4 + dataLen;
        if (!have(total)) break;
        std::string channel(reinterpret_cast<const char*>(p + used + 8), channelLen);
        relay(channel, p + used, total);
        used += total;
      } else {
        if (!have(8 + channelLen)) break;
        std::string pattern(reinterpret_cast<const char*>(p + used + 8), channelLen);
        used += 8 + channelLen;
        if (type == MESSAGE_TYPE_SUBSCRIBE)
          subscribe(c, std::move(pattern));
        else
          unsubscribe(c, pattern);
      }
    }
    c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(used));
  }

  void subscribe(Client& c, std::string pattern) {
    Subscription s;
    s.pattern = std::move(pattern);
    try {
      s.re = std::regex(s.pattern, std::regex::ECMAScript);
      s.valid = true;
    } catch (const std::regex_error&) {
      std::fprintf(stderr, "gravcomp-hub: client %s subscribed to an invalid regex \"%s\" (it matches nothing)\n",
                   c.name.c_str(), s.pattern.c_str());
    }
    if (g_verbose) std::fprintf(stderr, "gravcomp-hub: client %s subscribed to \"%s\"\n", c.name.c_str(), s.pattern.c_str());
    c.subs.push_back(std::move(s));
    c.matches.clear();
  }

  void unsubscribe(Client& c, const std::string& pattern) {
    for (auto it = c.subs.begin(); it != c.subs.end(); ++it) {
      if (it->pattern == pattern) {
        c.subs.erase(it);
        break;
      }
    }
    if (g_verbose) std::fprintf(stderr, "gravcomp-hub: client %s unsubscribed from \"%s\"\n", c.name.c_str(), pattern.c_str());
    c.matches.clear();
  }

  static bool wants(Client& c, const std::string& channel) {
    if (c.subs.empty()) return false;
    auto it = c.matches.find(channel);
    if (it != c.matches.end()) return it->second;
    bool any = false;
    for (const auto& s : c.subs) {
      try {
        any = s.valid && std::regex_match(channel, s.re);
      } catch (const std::regex_error&) {  // too complex for std::regex: treat as no match
        any = false;
      }
      if (any) break;
    }
    if (c.matches.size() > 10000) c.matches.clear();
    c.matches.emplace(channel, any);
    return any;
  }

  // `request` is the client's PUBLISH request; the hub forwards it byte for byte (same framing).
  void relay(const std::string& channel, const std::uint8_t* request, std::size_t size) {
    Frame frame;
    for (auto& target : clients_) {
      if (target->dead || !target->handshaken || !wants(*target, channel)) continue;
      if (!frame) frame = std::make_shared<const std::vector<std::uint8_t>>(request, request + size);
      enqueue(*target, frame);
    }
  }

  void enqueue(Client& c, const Frame& f) {
    if (c.dead) return;
    if (c.outBytes + f->size() > MAX_QUEUED_BYTES) {
      drop(c, ("does not read: over " + std::to_string(MAX_QUEUED_BYTES >> 20) + " MiB queued, disconnected").c_str());
      return;
    }
    c.out.push_back(f);
    c.outBytes += f->size();
  }

  void flush(Client& c) {
    while (!c.dead && !c.out.empty()) {
      iovec iov[64];
      int n = 0;
      for (auto it = c.out.begin(); it != c.out.end() && n < 64; ++it, ++n) {
        const std::size_t skip = (n == 0) ? c.outOffset : 0;
        iov[n].iov_base = const_cast<std::uint8_t*>((*it)->data() + skip);
        iov[n].iov_len = (*it)->size() - skip;
      }
      msghdr msg{};
      msg.msg_iov = iov;
      msg.msg_iovlen = static_cast<std::size_t>(n);
      const ssize_t w = sendmsg(c.fd, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (w < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return;
        drop(c, "disconnected");
        return;
      }
      std::size_t left = static_cast<std::size_t>(w);
      c.outBytes -= left;
      while (left > 0) {
        const std::size_t rest = c.out.front()->size() - c.outOffset;
        if (left >= rest) {
          left -= rest;
          c.out.pop_front();
          c.outOffset = 0;
        } else {
          c.outOffset += left;
          left = 0;
        }
      }
    }
  }

  int listenFd_;
  std::vector<std::unique_ptr<Client>> clients_;
};

[[noreturn]] void usageError(const std::string& msg) {
  std::fprintf(stderr, "gravcomp-hub: %s (usage: gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--verbose])\n",
               msg.c_str());
  std::exit(2);
}

void printHelp() {
  std::printf(
      "usage: gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--verbose]\n"
      "A hub for LCM's tcpq:// transport: clients use --lcm-url=tcpq://ADDR:P.\n"
      "  --port P        TCP port (0: any free port; the listening line tells which)\n"
      "  --bind ADDR     IPv4 address to listen on (default 127.0.0.1)\n"
      "  --allow-remote  allow a non-loopback ADDR (e.g. 0.0.0.0)\n"
      "  --verbose       log connections and subscriptions on stderr\n"
      "Prints \"gravcomp-hub listening on ADDR:P\" once ready; SIGINT/SIGTERM stop it.\n");
}

}  // namespace

struct HubOptions {
  std::string port;
  std::string bind = "127.0.0.1";
  bool allow_remote = false;
};

// --port P, --bind ADDR, --allow-remote, --verbose, --help; "--name=value" works too.
HubOptions parseArguments(int argc, char** argv) {
  HubOptions options;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string value;
    bool hasValue = false;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      hasValue = true;
    }
    auto needValue = [&]() -> std::string {
      if (hasValue) return value;
      if (i + 1 >= argc) usageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--port" || a == "-p") {
      options.port = needValue();
    } else if (a == "--bind" || a == "-b") {
      options.bind = needValue();
    } else if (a == "--allow-remote" && !hasValue) {
      options.allow_remote = true;
    } else if ((a == "--verbose" || a == "-v") && !hasValue) {
      g_verbose = true;
    } else if ((a == "--help" || a == "-h") && !hasValue) {
      printHelp();
      std::exit(0);
    } else {
      usageError("unknown argument \"" + std::string(argv[i]) + "\"");
    }
  }
  if (options.port.empty()) usageError("--port is required");
  return options;
}

// The address to listen on: loopback unless --allow-remote says otherwise.
sockaddr_in listenAddress(const HubOptions& options) {
  char* end = nullptr;
  errno = 0;
  const long port = std::strtol(options.port.c_str(), &end, 10);
  if (errno != 0 || end == options.port.c_str() || *end != '\0' || port < 0 || port > 65535)
    usageError("bad port \"" + options.port + "\"");
  const std::string bind = options.bind == "localhost" ? "127.0.0.1" : options.bind;
  sockaddr_in sin{};
  sin.sin_family = AF_INET;
  if (inet_pton(AF_INET, bind.c_str(), &sin.sin_addr) != 1) usageError("bad IPv4 address \"" + bind + "\"");
  const bool loopback = (ntohl(sin.sin_addr.s_addr) >> 24) == 127;
  if (!loopback && !options.allow_remote)
    usageError("refusing to listen on non-loopback address " + bind + " (add --allow-remote if you mean it)");
  sin.sin_port = htons(static_cast<std::uint16_t>(port));
  return sin;
}

// SIGINT and SIGTERM write to the self-pipe the hub's poll loop watches; SIGPIPE is ignored.
bool installSignals() {
  if (pipe2(g_signalPipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    std::perror("gravcomp-hub: pipe");
    return false;
  }
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return true;
}

// A listening, non-blocking socket on `sin` (its port filled in when it was 0), or -1 with a message.
int openListener(sockaddr_in& sin) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    std::perror("gravcomp-hub: socket");
    return -1;
  }
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&sin), sizeof sin) != 0 || listen(fd, 128) != 0) {
    char shown[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &sin.sin_addr, shown, sizeof shown);
    std::fprintf(stderr, "gravcomp-hub: cannot listen on %s:%u: %s\n", shown, unsigned{ntohs(sin.sin_port)}, std::strerror(errno));
    close(fd);
    return -1;
  }
  socklen_t len = sizeof sin;
  getsockname(fd, reinterpret_cast<sockaddr*>(&sin), &len);
  return fd;
}

int main(int argc, char** argv) {
  const HubOptions options = parseArguments(argc, argv);
  sockaddr_in sin = listenAddress(options);
  if (!installSignals()) return 1;
  const int fd = openListener(sin);
  if (fd < 0) return 2;
  char shown[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &sin.sin_addr, shown, sizeof shown);
  std::printf("gravcomp-hub listening on %s:%u\n", shown, unsigned{ntohs(sin.sin_port)});
  std::fflush(stdout);
  {
    Hub hub(fd);
    hub.run();
  }
  if (g_verbose) std::fprintf(stderr, "gravcomp-hub: stopped\n");
  return 0;
}
