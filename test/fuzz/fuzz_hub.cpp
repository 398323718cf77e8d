// Fuzz target: the hub's request parser on a byte stream, and its subscription matcher on a
// pattern and a channel (the input split at its first newline). Neither may crash, hang or read
// out of bounds; every request it accepts lies within the bytes it was given.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "channel_pattern.hpp"
#include "requests.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool handshaken = false;
  for (std::size_t used = 0; used < size;) {
    const gravcomp::hub::ParseResult r = gravcomp::hub::parseRequest(data + used, size - used, handshaken);
    if (r.status != gravcomp::hub::ParseResult::Ok) break;
    if (r.request.size == 0 || r.request.size > size - used) std::abort();
    handshaken = true;
    used += r.request.size;
  }
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = text.find('\n');
  const std::string_view pattern = text.substr(0, newline);
  const std::string_view channel = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
  std::string why;
  if (const auto compiled = gravcomp::hub::ChannelPattern::compile(pattern, why)) (void)compiled->matches(channel);
  else if (why.empty()) std::abort();  // a refusal always says why
  return 0;
}
