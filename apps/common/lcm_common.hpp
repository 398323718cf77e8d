// Small helpers shared by the LCM apps (plant, controller, hub, log tools).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace lcm {
class LCM;
}

namespace gravcomp::apps {

// The URL the apps use unless told otherwise: LCM's TCP hub (gravcomp-hub) on loopback.
// (Never LCM's default UDP multicast: all traffic stays on 127.0.0.1.)
inline constexpr const char* DEFAULT_LCM_URL = "tcpq://127.0.0.1:7700";

// Opens LCM at `url` (e.g. "tcpq://127.0.0.1:7700" or "memq://"); an empty url is refused (it would
// mean LCM's default UDP multicast). For tcpq URLs the hub must be running: LCM 1.3.1 reports good()
// without one, so the connection is checked (getFileno() >= 0) and TCP_NODELAY is set on the client
// socket (without it every hop stalls ~40 ms: Nagle + delayed ACK). Throws std::runtime_error with a
// one-line message, e.g. "cannot reach the LCM hub at tcpq://127.0.0.1:7700: is gravcomp-hub running?".
// If the hub goes away later, LCM reconnects by itself; the new socket then lacks TCP_NODELAY.
std::unique_ptr<lcm::LCM> openLcm(const std::string& url);

// Sets TCP_NODELAY on the LCM's socket if it has one (tcpq). Returns false if there is no socket or
// the option could not be set. openLcm() does this already.
bool setTcpNoDelay(lcm::LCM& lcm);

// Wall-clock time in microseconds since the Unix epoch (std::chrono::system_clock): the same clock
// LCM stamps received messages and log events with, so utimes compare across processes and logs.
// Not monotonic (it follows NTP steps); use std::chrono::steady_clock for measuring intervals.
std::int64_t utimeNow();

}  // namespace gravcomp::apps
