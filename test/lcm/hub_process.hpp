// gravcomp-hub as a child process on a free port, for the tests and the benchmarks (no gtest, no
// LCM here: the benchmarks include it too).
#pragma once

#include "process.hpp"

#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace gravcomp::testing {

// gravcomp-hub on a port of the kernel's choosing (--port 0): no collisions between parallel tests.
struct HubProcess {
  std::unique_ptr<Child> child;
  int port = -1;
  std::string listening;  // the line it printed

  std::string url() const { return "tcpq://127.0.0.1:" + std::to_string(port); }
};

inline HubProcess startHub(const std::vector<std::string>& extra = {}, Child::Output err = Child::Inherit) {
  HubProcess h;
  std::vector<std::string> args = {GRAVCOMP_HUB_EXE, "--port", "0"};
  args.insert(args.end(), extra.begin(), extra.end());
  h.child = std::make_unique<Child>(args, Child::Pipe, err);
  if (!h.child->started()) return h;
  if (auto line = h.child->readLine(5000)) {
    h.listening = *line;
    std::smatch m;
    if (std::regex_match(h.listening, m, std::regex(R"(gravcomp-hub listening on 127\.0\.0\.1:(\d+))")))
      h.port = std::stoi(m[1]);
  }
  return h;
}

}  // namespace gravcomp::testing
