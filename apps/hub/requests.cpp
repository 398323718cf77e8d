#include "requests.hpp"

#include <arpa/inet.h>

#include <cstring>

#include "tcpq_protocol.hpp"

namespace gravcomp::hub {
namespace {
std::uint32_t wordAt(const std::uint8_t* p) noexcept {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return ntohl(v);
}

ParseResult bad(const char* what, std::uint64_t value) noexcept {
  ParseResult r;
  r.status = ParseResult::Bad;
  r.error = what;
  r.bad_value = value;
  return r;
}
}  // namespace

ParseResult parseRequest(const std::uint8_t* data, std::size_t size, bool handshaken) noexcept {
  using namespace tcpq;
  ParseResult r;
  if (size < 8) return r;
  if (!handshaken) {
    // The magic and the client's protocol version (LCM's hub ignores the version too).
    if (wordAt(data) != MAGIC_CLIENT) return bad("sent a bad handshake (not an LCM tcpq client)", wordAt(data));
    r.status = ParseResult::Ok;
    r.request.type = Request::Handshake;
    r.request.size = 8;
    return r;
  }
  const std::uint32_t type = wordAt(data), channel_len = wordAt(data + 4);
  if (type != MESSAGE_TYPE_PUBLISH && type != MESSAGE_TYPE_SUBSCRIBE && type != MESSAGE_TYPE_UNSUBSCRIBE)
    return bad("sent an unknown message type", type);
  if (channel_len > MAX_CHANNEL_BYTES) return bad("sent a channel name too long, bytes:", channel_len);
  std::size_t total = 8 + std::size_t{channel_len};
  if (type == MESSAGE_TYPE_PUBLISH) {
    if (size < total + 4) return r;
    const std::uint32_t data_len = wordAt(data + total);
    if (data_len > MAX_DATA_BYTES) return bad("published a message too large, bytes:", data_len);
    total += 4 + std::size_t{data_len};
  }
  if (size < total) return r;
  r.status = ParseResult::Ok;
  r.request.type = type == MESSAGE_TYPE_PUBLISH ? Request::Publish : type == MESSAGE_TYPE_SUBSCRIBE ? Request::Subscribe : Request::Unsubscribe;
  r.request.channel = std::string_view(reinterpret_cast<const char*>(data + 8), channel_len);
  r.request.size = total;
  return r;
}

}  // namespace gravcomp::hub
