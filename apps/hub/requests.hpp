#pragma once
// Parsing what a tcpq client sends (tcpq_protocol.hpp), one request at a time, from the bytes
// received so far. No allocation, no exceptions: a fuzz target drives it directly.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gravcomp::hub {

struct Request {
  enum Type { Handshake, Publish, Subscribe, Unsubscribe } type = Handshake;
  std::string_view channel;  ///< Publish: the channel; (Un)Subscribe: the pattern
  std::size_t size = 0;      ///< bytes of the whole request (a Publish is relayed as they are)
};

struct ParseResult {
  enum Status { Incomplete, Ok, Bad } status = Incomplete;
  Request request;
  const char* error = "";      ///< Bad: what was wrong
  std::uint64_t bad_value = 0;  ///< Bad: the offending number (type or length)
};

/// The first request in `data` (`size` bytes); a client sends its handshake first.
ParseResult parseRequest(const std::uint8_t* data, std::size_t size, bool handshaken) noexcept;

}  // namespace gravcomp::hub
