// Logs written before a type gained fields at its end (lcmtypes/legacy holds those versions):
// such a message is the current one's first bytes under another fingerprint, so it is read by
// putting the current fingerprint in front, zeros for the fields it lacks, and each lacking
// field's "none" where zero would say something.

#include <cstring>
#include <vector>

#include <gravcomp_lcm/lcmt_controller_status_before_cables.hpp>
#include <gravcomp_lcm/lcmt_controller_status_before_payload.hpp>
#include <gravcomp_lcm/lcmt_plant_truth_before_cables.hpp>
#include <gravcomp_lcm/lcmt_plant_truth_before_payload.hpp>

#include "gravcomp/logs/messages.hpp"

namespace gravcomp::logs {
namespace {

void putHash(std::int64_t hash, std::uint8_t* out) {
  const auto h = static_cast<std::uint64_t>(hash);
  for (int k = 0; k < 8; ++k) out[k] = static_cast<std::uint8_t>(h >> (56 - 8 * k));
}

// Whether `data` is a whole message of Old; if so, decoded into m as New with New's extra fields zero.
template <class Old, class New>
bool asOlder(New& m, const void* data, int size) {
  if (size < 8 || decodeHash(data) != Old::getHash() || size != Old().getEncodedSize()) return false;
  const int full = New().getEncodedSize();
  if (full < size) return false;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(full), 0);
  std::memcpy(bytes.data(), data, static_cast<std::size_t>(size));
  putHash(New::getHash(), bytes.data());
  return m.decode(bytes.data(), 0, full) == full;
}

void noPayload(gravcomp_lcm::lcmt_controller_status& m) {
  for (double& s : m.payload_sigma) s = -1.0;  // "before any estimate"
  m.payload_state = gravcomp_lcm::lcmt_controller_status::PAYLOAD_NONE;
}

}  // namespace

bool fromOlderVersion(gravcomp_lcm::lcmt_controller_status& m, const void* data, int size) {
  if (asOlder<gravcomp_lcm::lcmt_controller_status_before_payload>(m, data, size)) {
    noPayload(m);
    return true;
  }
  if (asOlder<gravcomp_lcm::lcmt_controller_status_before_cables>(m, data, size)) {
    // Before the elastic estimate the terms used the joint state's positions, which the status
    // did not carry; and no hold was named.
    for (double& q : m.estimated_position) q = 0.0;
    m.hold_pair = -1;
    m.hold_side = 0;
    noPayload(m);
    return true;
  }
  return false;
}

bool fromOlderVersion(gravcomp_lcm::lcmt_plant_truth& m, const void* data, int size) {
  return asOlder<gravcomp_lcm::lcmt_plant_truth_before_payload>(m, data, size) ||
         asOlder<gravcomp_lcm::lcmt_plant_truth_before_cables>(m, data, size);
}

}  // namespace gravcomp::logs
