#include "lcm_common.hpp"

#include <lcm/lcm-cpp.hpp>

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

namespace gravcomp::apps {
namespace {

struct TcpqTarget {
  std::string host = "127.0.0.1";
  std::string port = "7700";
};

// "tcpq://HOST:PORT?opts" -> HOST, PORT (LCM's defaults: 127.0.0.1, 7700).
TcpqTarget parseTcpq(const std::string& url) {
  TcpqTarget t;
  std::string network = url.substr(7);
  network = network.substr(0, network.find('?'));
  if (network.empty()) return t;
  const auto colon = network.find(':');
  if (colon != 0) t.host = network.substr(0, colon);
  if (colon != std::string::npos && colon + 1 < network.size()) t.port = network.substr(colon + 1);
  return t;
}

// A plain TCP connect to the hub's port (closed at once): tells "no hub" apart without LCM's own
// three lines of complaints on stderr.
bool hubAnswers(const TcpqTarget& t) {
  addrinfo hints{};
  hints.ai_family = AF_INET;  // LCM's tcpq client is IPv4 only
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (getaddrinfo(t.host.c_str(), t.port.c_str(), &hints, &res) != 0 || res == nullptr) return false;
  bool ok = false;
  const int fd = socket(res->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd >= 0) {
    ok = connect(fd, res->ai_addr, res->ai_addrlen) == 0;
    close(fd);
  }
  freeaddrinfo(res);
  return ok;
}

}  // namespace

bool setTcpNoDelay(lcm::LCM& lcm) {
  const int fd = lcm.getFileno();
  if (fd < 0) return false;
  const int one = 1;
  return setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one) == 0;
}

std::unique_ptr<lcm::LCM> openLcm(const std::string& url) {
  if (url.empty())
    throw std::runtime_error("no LCM URL given (LCM's default would be UDP multicast): use e.g. " +
                             std::string(DEFAULT_LCM_URL));
  const bool tcpq = url.rfind("tcpq://", 0) == 0;
  const std::string noHub = "cannot reach the LCM hub at " + url + ": is gravcomp-hub running?";
  if (tcpq && !hubAnswers(parseTcpq(url))) throw std::runtime_error(noHub);
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) throw std::runtime_error("cannot open LCM at " + url);
  if (tcpq) {
    if (lcm->getFileno() < 0) throw std::runtime_error(noHub);
    if (!setTcpNoDelay(*lcm)) throw std::runtime_error("cannot set TCP_NODELAY on the LCM socket for " + url);
  }
  return lcm;
}

std::int64_t utimeNow() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace gravcomp::apps
