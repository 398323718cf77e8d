#include "gravcomp/logs/messages.hpp"

#include <cstring>

namespace gravcomp::logs {
namespace {

std::int32_t be32(const std::uint8_t* p) {
  return static_cast<std::int32_t>((std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                                   (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]});
}

// One LCM string at `pos`: int32 length (including the NUL), bytes, NUL. Advances pos.
std::string skipString(const std::uint8_t* p, int size, int& pos, const char* what) {
  if (size - pos < 4) return std::string("ends inside ") + what;
  const std::int32_t len = be32(p + pos);
  pos += 4;
  if (len < 1 || len > size - pos) return std::string("bad length ") + std::to_string(len) + " of " + what;
  if (p[pos + len - 1] != 0) return std::string(what) + " is not NUL-terminated";
  pos += len;
  return "";
}

}  // namespace

std::int64_t decodeHash(const void* data) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint64_t h = 0;
  for (int i = 0; i < 8; ++i) h = (h << 8) | p[i];
  return static_cast<std::int64_t>(h);
}

std::string decodeExactly(gravcomp_lcm::lcmt_robot_description& m, const void* data, int size) {
  using T = gravcomp_lcm::lcmt_robot_description;
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (size < 8) return "does not decode as " + std::string(T::getTypeName());
  if (decodeHash(data) != T::getHash()) return "not a " + std::string(T::getTypeName()) + " (fingerprint differs)";
  int pos = 16;  // fingerprint, utime
  if (size < pos) return "ends inside utime";
  for (const char* what : {"robot_name", "base_frame"}) {
    const std::string why = skipString(p, size, pos, what);
    if (!why.empty()) return why;
  }
  if (size - pos < 4) return "ends inside num_joints";
  const std::int32_t n = be32(p + pos);
  pos += 4;
  if (n < 0 || n > MAX_JOINTS)
    return "num_joints = " + std::to_string(n) + " is outside 0.." + std::to_string(MAX_JOINTS);
  for (std::int32_t i = 0; i < n; ++i) {
    const std::string why = skipString(p, size, pos, "a joint name");
    if (!why.empty()) return why;
  }
  return decodeExactly<T>(m, data, size);
}

}  // namespace gravcomp::logs
