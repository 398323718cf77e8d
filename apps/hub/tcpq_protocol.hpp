// LCM's "tcpq" hub protocol, as LCM 1.3.1 speaks it (lcm/lcm_tcpq.c, the C client;
// lcm-java/lcm/lcm/TCPProvider.java and TCPService.java, the Java client and hub).
//
// Every word is a 32-bit unsigned integer in network byte order (big-endian).
//   handshake   client -> hub: MAGIC_CLIENT, VERSION      hub -> client: MAGIC_SERVER, VERSION
//               (the hub sends its two words as soon as it accepts; clients check only the magic)
//   client -> hub:  PUBLISH     channel_len, channel bytes, data_len, data bytes
//                   SUBSCRIBE   channel_len, channel bytes   (a regex; must match the whole name)
//                   UNSUBSCRIBE channel_len, channel bytes   (removes one subscription with that
//                                                            exact regex string)
//   hub -> client:  PUBLISH     channel_len, channel bytes, data_len, data bytes
// Channel names carry no terminating NUL. The hub relays a published message once to every client
// (the publisher included) that has at least one subscription matching the channel.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gravcomp::tcpq {

inline constexpr std::uint32_t MAGIC_SERVER = 0x287617fa;  // first word sent by the hub
inline constexpr std::uint32_t MAGIC_CLIENT = 0x287617fb;  // first word sent by a client
inline constexpr std::uint32_t VERSION = 0x0100;           // second word, both ways
inline constexpr std::uint32_t MESSAGE_TYPE_PUBLISH = 1;
inline constexpr std::uint32_t MESSAGE_TYPE_SUBSCRIBE = 2;
inline constexpr std::uint32_t MESSAGE_TYPE_UNSUBSCRIBE = 3;

// gravcomp-hub's own limits (LCM's protocol has none): a client breaking them is disconnected.
// LCM itself refuses channel names over 63 bytes (LCM_MAX_CHANNEL_NAME_LENGTH).
inline constexpr std::uint32_t MAX_CHANNEL_BYTES = 256;      // a channel name or a subscription pattern
inline constexpr std::uint32_t MAX_DATA_BYTES = 256u << 20;  // 256 MiB per message
inline constexpr std::size_t MAX_SUBSCRIPTIONS = 64;         // per client

}  // namespace gravcomp::tcpq
