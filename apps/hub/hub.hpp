#pragma once
// The hub's event loop: one thread, poll(), non-blocking sockets with TCP_NODELAY.
//  * Subscriptions match with ChannelPattern (linear time, whatever the pattern), cached per
//    client and channel.
//  * A client is written to only when it can take it: a socket that would block is left alone
//    until poll() says it is writable, so a thousand clients that never read cost nothing per
//    message but a queue entry.
//  * Each client's queue holds at most `client_queue_bytes`; past that its oldest messages are
//    dropped (LCM is best-effort) and counted, and the hub says so on stderr in one line at most
//    once a second for all clients (so that its own log cannot stall it).
//  * Each client gets at most 64 requests handled and 256 KiB read per turn (the rest waits for
//    the next turn, and TCP pushes back on the sender), so a flooding client cannot starve the
//    others, whatever the fan-out; the stop flag is looked at between clients.
//  * A client may hold 64 subscriptions of at most 256 bytes; beyond, it is disconnected.
//  * Its own log lines are rate-limited (at most 10 a second, then a count), so that a client
//    provoking them, or a stderr nobody reads, cannot stall it; out of descriptors, it stops
//    accepting for 100 ms instead of spinning; out of memory, it drops the client that asked.

#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gravcomp::hub {

struct HubSettings {
  std::size_t client_queue_bytes = std::size_t{1} << 20;
  bool verbose = false;
};

struct Client;

class Hub {
 public:
  /// listen_fd: a listening non-blocking socket; wake_fd: readable when `stop` was set.
  Hub(int listen_fd, int wake_fd, const volatile std::sig_atomic_t& stop, const HubSettings& settings);
  ~Hub();
  Hub(const Hub&) = delete;
  Hub& operator=(const Hub&) = delete;
  /// Until the stop flag is set.
  void run();

 private:
  void acceptAll();
  void receive(Client& c);
  void parse(Client& c);
  void subscribe(Client& c, std::string_view pattern);
  void unsubscribe(Client& c, std::string_view pattern);
  void relay(std::string_view channel, const std::uint8_t* request, std::size_t size);
  void enqueue(Client& c, const std::shared_ptr<const std::vector<std::uint8_t>>& frame);
  void flush(Client& c);
  void drop(Client& c, const char* why);
  void reportDrops(bool final);
  void say(const std::string& line);
  void handle(Client& c);
  void removeDead();

  int listen_fd_, wake_fd_;
  const volatile std::sig_atomic_t& stop_;
  HubSettings settings_;
  std::vector<std::unique_ptr<Client>> clients_;
  // Messages dropped since the last report, by how many clients (one named), and in all.
  long unreported_drops_ = 0, dropping_clients_ = 0, total_drops_ = 0;
  std::string dropping_example_;
  std::chrono::steady_clock::time_point last_report_{};
  // say(): lines this second, and those held back; accept() paused until (out of descriptors).
  int said_this_second_ = 0;
  long held_back_ = 0;
  std::chrono::steady_clock::time_point second_start_{}, accept_paused_until_{};
};

}  // namespace gravcomp::hub
