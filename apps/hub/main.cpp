// gravcomp-hub: a hub for LCM's tcpq:// transport (replaces LCM's Java lcm.lcm.TCPService).
//
//   gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--client-queue BYTES] [--verbose]
//
// Listens on 127.0.0.1 by default and refuses non-loopback addresses unless --allow-remote is given.
// Prints "gravcomp-hub listening on ADDR:PORT" (flushed) once it accepts connections; --port 0 picks
// a free port and that line tells which. The event loop is hub.cpp. SIGINT/SIGTERM: clean
// shutdown, exit 0. Bad arguments or an address in use: one line, exit 2.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <stdexcept>

#include "command_line.hpp"
#include "hub.hpp"

namespace {

int g_signalPipe[2] = {-1, -1};
volatile std::sig_atomic_t g_stop = 0;
gravcomp::hub::HubSettings g_settings;

void onSignal(int) {
  const int saved = errno;
  g_stop = 1;
  const char c = 1;
  [[maybe_unused]] const ssize_t n = write(g_signalPipe[1], &c, 1);
  errno = saved;
}

[[noreturn]] void usageError(const std::string& msg) {
  throw gravcomp::cli::UsageError(msg + " (usage: gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--client-queue BYTES] [--verbose])");
}

void printHelp() {
  std::printf(
      "usage: gravcomp-hub --port P [--bind ADDR] [--allow-remote] [--client-queue BYTES] [--verbose]\n"
      "A hub for LCM's tcpq:// transport: clients use --lcm-url=tcpq://ADDR:P.\n"
      "  --port P              TCP port (0: any free port; the listening line tells which)\n"
      "  --bind ADDR           IPv4 address to listen on (default 127.0.0.1)\n"
      "  --allow-remote        allow a non-loopback ADDR (e.g. 0.0.0.0)\n"
      "  --client-queue BYTES  most bytes queued for one client (default 1048576); past it that\n"
      "                        client's oldest messages are dropped and counted (LCM is best-effort)\n"
      "  --verbose             log connections and subscriptions on stderr\n"
      "Subscriptions match the whole channel name, in linear time, with this subset of POSIX\n"
      "extended regular expressions: literals, '.', classes [abc] [a-z] [^...], '*' '+' '?', '|',\n"
      "'( )', '\\' escapes, '^' and '$' at the ends. Others ({m,n}, back-references, [:alpha:]...)\n"
      "match nothing, and the hub says so. A client that does not read only loses its own oldest\n"
      "messages; nothing it does slows the others.\n"
      "Prints \"gravcomp-hub listening on ADDR:P\" once ready; SIGINT/SIGTERM stop it.\n");
}

}  // namespace

struct HubOptions {
  bool help = false;
  std::string port;
  std::string bind = "127.0.0.1";
  std::string client_queue;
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
    } else if (a == "--client-queue") {
      options.client_queue = needValue();
    } else if (a == "--allow-remote" && !hasValue) {
      options.allow_remote = true;
    } else if ((a == "--verbose" || a == "-v") && !hasValue) {
      g_settings.verbose = true;
    } else if ((a == "--help" || a == "-h") && !hasValue) {
      options.help = true;
      return options;
    } else {
      usageError("unknown argument \"" + std::string(argv[i]) + "\"");
    }
  }
  if (options.port.empty()) usageError("--port is required");
  if (!options.client_queue.empty()) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long bytes = std::strtoull(options.client_queue.c_str(), &end, 10);
    if (errno != 0 || end == options.client_queue.c_str() || *end != '\0' || options.client_queue[0] == '-' || bytes < 1024 ||
        bytes > (1ull << 34))
      usageError("--client-queue takes a number of bytes from 1024 to 2^34, got \"" + options.client_queue + "\"");
    g_settings.client_queue_bytes = static_cast<std::size_t>(bytes);
  }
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

// A listening, non-blocking socket on `sin` (its port filled in when it was 0); throws when there is none.
int openListener(sockaddr_in& sin) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&sin), sizeof sin) != 0 || listen(fd, 128) != 0) {
    const std::string why = std::strerror(errno);
    char shown[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &sin.sin_addr, shown, sizeof shown);
    close(fd);
    throw std::runtime_error("cannot listen on " + std::string(shown) + ":" + std::to_string(ntohs(sin.sin_port)) + ": " + why);
  }
  socklen_t len = sizeof sin;
  getsockname(fd, reinterpret_cast<sockaddr*>(&sin), &len);
  return fd;
}

// A hub serves many clients: as many descriptors as the system lets this process have.
void raiseDescriptorLimit() {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
  }
}

// Bad arguments and a socket it cannot listen on throw: one line and exit 2 (cli::runReportingErrors).
int run(int argc, char** argv) {
  const HubOptions options = parseArguments(argc, argv);
  if (options.help) {
    printHelp();
    return 0;
  }
  raiseDescriptorLimit();
  sockaddr_in sin = listenAddress(options);
  if (!installSignals()) return 1;
  const int fd = openListener(sin);
  char shown[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &sin.sin_addr, shown, sizeof shown);
  std::printf("gravcomp-hub listening on %s:%u\n", shown, unsigned{ntohs(sin.sin_port)});
  std::fflush(stdout);
  {
    gravcomp::hub::Hub hub(fd, g_signalPipe[0], g_stop, g_settings);
    hub.run();
  }
  if (g_settings.verbose) std::fprintf(stderr, "gravcomp-hub: stopped\n");
  return 0;
}

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-hub", &run, argc, argv); }
