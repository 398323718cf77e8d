#include "hub.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <limits.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <optional>
#include <string>
#include <new>
#include <unordered_map>

#include "channel_pattern.hpp"
#include "gravcomp/text.hpp"
#include "requests.hpp"
#include "tcpq_protocol.hpp"

namespace gravcomp::hub {
namespace {
using Frame = std::shared_ptr<const std::vector<std::uint8_t>>;
using Clock = std::chrono::steady_clock;
constexpr std::size_t kReadBudget = 256 * 1024;  // per client and turn
constexpr int kRequestBudget = 64;                // per client and turn
constexpr std::size_t kMatchCacheEntries = 1000;
constexpr int kLinesPerSecond = 10;
constexpr int kKernelSendBuffer = 64 * 1024;  // Linux doubles it

void putWord(std::vector<std::uint8_t>& b, std::uint32_t v) {
  const std::uint32_t n = htonl(v);
  const auto* p = reinterpret_cast<const std::uint8_t*>(&n);
  b.insert(b.end(), p, p + 4);
}

// Names and patterns come from the network: shown escaped (text.hpp), and at most this long.
constexpr std::size_t kShownPatternBytes = 200;
std::string shown(std::string_view pattern) { return printable(std::string(pattern), kShownPatternBytes); }

struct Subscription {
  std::string pattern;
  std::optional<ChannelPattern> compiled;  // empty: outside the supported syntax, matches nothing
};
}  // namespace

struct Client {
  int fd = -1;
  std::string name;  // "127.0.0.1:54321"
  bool handshaken = false, dead = false;
  bool blocked = false;  // the socket would block: wait for POLLOUT
  std::vector<std::uint8_t> in;
  bool backlog = false;  // complete requests left in `in` for the next turn
  std::deque<Frame> out;  // the first one is sent from out_offset on
  std::size_t out_offset = 0, out_bytes = 0;
  std::vector<Subscription> subs;
  std::unordered_map<std::string, bool> matches;  // channel -> any subscription matches
  long dropped = 0;                // since it connected
  bool dropped_since_report = false;

  bool wants(const std::string& channel) {
    if (subs.empty()) return false;
    if (const auto it = matches.find(channel); it != matches.end()) return it->second;
    bool any = false;
    for (const Subscription& s : subs)
      if (s.compiled && s.compiled->matches(channel)) {
        any = true;
        break;
      }
    if (matches.size() >= kMatchCacheEntries) matches.clear();
    matches.emplace(channel, any);
    return any;
  }
};

Hub::Hub(int listen_fd, int wake_fd, const volatile std::sig_atomic_t& stop, const HubSettings& settings)
    : listen_fd_(listen_fd), wake_fd_(wake_fd), stop_(stop), settings_(settings) {}

Hub::~Hub() {
  reportDrops(true);
  for (auto& c : clients_) close(c->fd);
  close(listen_fd_);
}

void Hub::run() {
  std::vector<pollfd> fds;
  while (!stop_) {
    fds.clear();
    fds.push_back({wake_fd_, POLLIN, 0});
    const bool accepting = Clock::now() >= accept_paused_until_;
    fds.push_back({accepting ? listen_fd_ : -1, POLLIN, 0});
    bool backlog = false;
    for (auto& c : clients_) {
      fds.push_back({c->fd, static_cast<short>((c->backlog ? 0 : POLLIN) | (c->blocked ? POLLOUT : 0)), 0});
      backlog = backlog || c->backlog;
    }
    // With work left over, or drops or log lines to report, or accepting paused: wake in time.
    const int timeout = backlog ? 0 : (unreported_drops_ > 0 || held_back_ > 0 || !accepting) ? 100 : -1;
    if (poll(fds.data(), fds.size(), timeout) < 0) {
      if (errno == EINTR) continue;
      say(std::string("gravcomp-hub: poll: ") + std::strerror(errno));
      return;
    }
    if (fds[0].revents || stop_) return;  // SIGINT or SIGTERM
    // Clients first (their pollfds follow the two fixed ones, in order), then new connections.
    const std::size_t n = clients_.size();
    for (std::size_t i = 0; i < n && !stop_; ++i) {
      Client& c = *clients_[i];
      const short ev = fds[i + 2].revents;
      if (ev & (POLLOUT | POLLERR | POLLHUP)) c.blocked = false;
      if (c.backlog || (ev & (POLLIN | POLLHUP | POLLERR))) handle(c);
    }
    for (auto& c : clients_)
      if (!c->dead && !c->blocked && !c->out.empty()) flush(*c);
    if (fds[1].revents & POLLIN) acceptAll();
    removeDead();
    reportDrops(false);
    if (held_back_ > 0) say("");
  }
}

// A client's turn: read (unless requests are still waiting), then handle a bounded number.
// Memory it cannot have ends its connection, not the hub.
void Hub::handle(Client& c) {
  try {
    if (!c.backlog) receive(c);
    parse(c);
  } catch (const std::bad_alloc&) {
    c.in.clear();
    c.in.shrink_to_fit();
    drop(c, "asked for more memory than there is: disconnected");
  }
}

namespace {
// Writes one line to stderr only if that cannot block (a pipe nobody drains would stop the hub):
// poll says at least PIPE_BUF bytes fit, and a line shorter than that is written whole.
bool writeLineIfPossible(std::string line) {
  line += '\n';
  if (line.size() > PIPE_BUF) line.resize(PIPE_BUF - 1), line += '\n';
  pollfd p{STDERR_FILENO, POLLOUT, 0};
  if (poll(&p, 1, 0) != 1 || !(p.revents & POLLOUT)) return false;
  return write(STDERR_FILENO, line.data(), line.size()) == static_cast<ssize_t>(line.size());
}
}  // namespace

// One line on stderr, at most kLinesPerSecond a second; the rest are counted and said as a number.
void Hub::say(const std::string& line) {
  const auto now = Clock::now();
  if (now - second_start_ >= std::chrono::seconds(1)) {
    if (held_back_ > 0) writeLineIfPossible("gravcomp-hub: " + std::to_string(held_back_) + " more log lines held back in the last second");
    second_start_ = now;
    said_this_second_ = 0;
    held_back_ = 0;
  }
  if (line.empty()) return;
  if (said_this_second_++ >= kLinesPerSecond || !writeLineIfPossible(line)) ++held_back_;
}

void Hub::acceptAll() {
  for (;;) {
    sockaddr_in peer{};
    socklen_t len = sizeof peer;
    const int fd = accept4(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      if (errno == EMFILE || errno == ENFILE) {
        say("gravcomp-hub: out of file descriptors: new connections wait");
        accept_paused_until_ = Clock::now() + std::chrono::milliseconds(100);
      } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
        say(std::string("gravcomp-hub: accept: ") + std::strerror(errno));
      }
      return;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    // A fixed kernel send buffer: with autotuning each client that never reads could pin
    // megabytes of kernel memory, and cost a copy per message until it did.
    const int send_buffer = kKernelSendBuffer;
    setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &send_buffer, sizeof send_buffer);
    auto c = std::make_unique<Client>();
    c->fd = fd;
    char addr[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &peer.sin_addr, addr, sizeof addr);
    c->name = std::string(addr) + ":" + std::to_string(ntohs(peer.sin_port));
    // Like LCM's hub: the server's magic and version go out at once, before the client's arrive.
    auto hello = std::make_shared<std::vector<std::uint8_t>>();
    putWord(*hello, tcpq::MAGIC_SERVER);
    putWord(*hello, tcpq::VERSION);
    enqueue(*c, hello);
    flush(*c);
    if (settings_.verbose) say("gravcomp-hub: client " + c->name + " connected");
    clients_.push_back(std::move(c));
  }
}

void Hub::drop(Client& c, const char* why) {
  if (c.dead) return;
  c.dead = true;
  if (settings_.verbose || std::strcmp(why, "disconnected") != 0) say("gravcomp-hub: client " + c.name + " " + why);
}

void Hub::reportDrops(bool final) {
  if (unreported_drops_ == 0) return;
  const auto now = Clock::now();
  if (!final && now - last_report_ < std::chrono::seconds(1)) return;
  say("gravcomp-hub: " + std::to_string(dropping_clients_) + " client" + (dropping_clients_ == 1 ? "" : "s") + " not keeping up (" +
      dropping_example_ + (dropping_clients_ > 1 ? " and others" : "") + "): " + std::to_string(unreported_drops_) +
      " of their oldest messages dropped since the last report, " + std::to_string(total_drops_) + " in all");
  unreported_drops_ = dropping_clients_ = 0;
  for (auto& c : clients_) c->dropped_since_report = false;
  last_report_ = now;
}

void Hub::removeDead() {
  for (std::size_t i = 0; i < clients_.size();) {
    if (clients_[i]->dead) {
      if (settings_.verbose && clients_[i]->dropped > 0)
        say("gravcomp-hub: client " + clients_[i]->name + " had " + std::to_string(clients_[i]->dropped) + " messages dropped");
      close(clients_[i]->fd);
      clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
}

void Hub::receive(Client& c) {
  if (c.dead) return;
  std::uint8_t buf[65536];
  for (std::size_t taken = 0; taken < kReadBudget;) {
    const ssize_t r = recv(c.fd, buf, sizeof buf, 0);
    if (r > 0) {
      c.in.insert(c.in.end(), buf, buf + r);
      taken += static_cast<std::size_t>(r);
      if (static_cast<std::size_t>(r) < sizeof buf) break;
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    drop(c, "disconnected");  // 0: an orderly close; ECONNRESET and friends: an abrupt exit
    break;
  }
  // Whatever arrived before a disconnect still counts (a client may publish, then quit).
  parse(c);
}

// Consumes up to kRequestBudget complete requests of c.in; `backlog` says whether more wait.
void Hub::parse(Client& c) {
  std::size_t used = 0;
  c.backlog = false;
  for (int handled = 0; !c.dead; ++handled) {
    if (handled == kRequestBudget) {
      c.backlog = parseRequest(c.in.data() + used, c.in.size() - used, c.handshaken).status != ParseResult::Incomplete;
      break;
    }
    const ParseResult r = parseRequest(c.in.data() + used, c.in.size() - used, c.handshaken);
    if (r.status == ParseResult::Incomplete) break;
    if (r.status == ParseResult::Bad) {
      drop(c, (std::string(r.error) + " " + std::to_string(r.bad_value)).c_str());
      break;
    }
    switch (r.request.type) {
      case Request::Handshake: c.handshaken = true; break;
      case Request::Publish: relay(r.request.channel, c.in.data() + used, r.request.size); break;
      case Request::Subscribe: subscribe(c, r.request.channel); break;
      case Request::Unsubscribe: unsubscribe(c, r.request.channel); break;
    }
    used += r.request.size;
  }
  c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(used));
  if (c.in.capacity() > (std::size_t{1} << 20) && c.in.size() < c.in.capacity() / 4) c.in.shrink_to_fit();  // after a huge message
}

void Hub::subscribe(Client& c, std::string_view pattern) {
  if (c.subs.size() >= tcpq::MAX_SUBSCRIPTIONS) {
    drop(c, ("subscribed more than " + std::to_string(tcpq::MAX_SUBSCRIPTIONS) + " times: disconnected").c_str());
    return;
  }
  Subscription s;
  s.pattern = std::string(pattern);
  std::string why;
  s.compiled = ChannelPattern::compile(pattern, why);
  if (!s.compiled)
    say("gravcomp-hub: client " + c.name + " subscribed to \"" + shown(pattern) + "\", which uses " + why + ": it matches nothing");
  else if (settings_.verbose)
    say("gravcomp-hub: client " + c.name + " subscribed to \"" + shown(pattern) + "\"");
  c.subs.push_back(std::move(s));
  c.matches.clear();
}

void Hub::unsubscribe(Client& c, std::string_view pattern) {
  for (auto it = c.subs.begin(); it != c.subs.end(); ++it) {
    if (it->pattern == pattern) {
      c.subs.erase(it);
      break;
    }
  }
  if (settings_.verbose) say("gravcomp-hub: client " + c.name + " unsubscribed from \"" + shown(pattern) + "\"");
  c.matches.clear();
}

// `request` is the client's PUBLISH request; the hub forwards it byte for byte (same framing).
void Hub::relay(std::string_view channel_view, const std::uint8_t* request, std::size_t size) {
  const std::string channel(channel_view);  // once, for every client's cache
  Frame frame;
  for (auto& target : clients_) {
    if (target->dead || !target->handshaken || !target->wants(channel)) continue;
    if (!frame) frame = std::make_shared<const std::vector<std::uint8_t>>(request, request + size);
    enqueue(*target, frame);
  }
}

// Past the cap the oldest whole messages go (not one already partly sent: that would break the
// framing); a message larger than the cap still goes out, alone.
void Hub::enqueue(Client& c, const Frame& f) {
  if (c.dead) return;
  while (c.out_bytes + f->size() > settings_.client_queue_bytes) {
    const bool front_started = c.out_offset > 0;
    if (c.out.size() <= (front_started ? 1u : 0u)) break;
    const auto oldest = c.out.begin() + (front_started ? 1 : 0);
    c.out_bytes -= (*oldest)->size();
    c.out.erase(oldest);
    ++c.dropped;
    ++unreported_drops_;
    ++total_drops_;
    if (!c.dropped_since_report) {
      c.dropped_since_report = true;
      if (dropping_clients_++ == 0) dropping_example_ = c.name;
    }
  }
  c.out.push_back(f);
  c.out_bytes += f->size();
}

void Hub::flush(Client& c) {
  while (!c.dead && !c.out.empty()) {
    iovec iov[64];
    int n = 0;
    for (auto it = c.out.begin(); it != c.out.end() && n < 64; ++it, ++n) {
      const std::size_t skip = (n == 0) ? c.out_offset : 0;
      iov[n].iov_base = const_cast<std::uint8_t*>((*it)->data() + skip);
      iov[n].iov_len = (*it)->size() - skip;
    }
    msghdr msg{};
    msg.msg_iov = iov;
    msg.msg_iovlen = static_cast<std::size_t>(n);
    const ssize_t w = sendmsg(c.fd, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        c.blocked = true;  // until poll() says it can take more
        return;
      }
      drop(c, "disconnected");
      return;
    }
    std::size_t left = static_cast<std::size_t>(w);
    c.out_bytes -= left;
    while (left > 0) {
      const std::size_t rest = c.out.front()->size() - c.out_offset;
      if (left >= rest) {
        left -= rest;
        c.out.pop_front();
        c.out_offset = 0;
      } else {
        c.out_offset += left;
        left = 0;
      }
    }
  }
}

}  // namespace gravcomp::hub
