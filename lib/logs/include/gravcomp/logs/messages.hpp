#pragma once
// The gravcomp LCM messages, field by field: one visit() per type lists every field once, in the
// order of gravcomp-log csv's columns; checking, the column names and the values are visitors
// (known_channels.hpp, message_columns.hpp).

#include <gravcomp_lcm/lcmt_accelerometer.hpp>
#include <gravcomp_lcm/lcmt_controller_status.hpp>
#include <gravcomp_lcm/lcmt_gyro.hpp>
#include <gravcomp_lcm/lcmt_joint_state.hpp>
#include <gravcomp_lcm/lcmt_plant_truth.hpp>
#include <gravcomp_lcm/lcmt_robot_description.hpp>
#include <gravcomp_lcm/lcmt_torque_command.hpp>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace gravcomp::logs {

inline constexpr int MAX_JOINTS = gravcomp_lcm::lcmt_joint_state::MAX_JOINTS;  // every joint array's size

inline const char* const XYZ[] = {"x", "y", "z"};
inline const char* const WXYZ[] = {"w", "x", "y", "z"};
inline const char* const MXYZ[] = {"m", "x", "y", "z"};  // a payload's mass, then its centre of mass
// The truth's attachments: 8 slots, each with a centre of mass.
inline const char* const SLOTS[] = {"0", "1", "2", "3", "4", "5", "6", "7"};
inline const char* const SLOT_XYZ[] = {"0_x", "0_y", "0_z", "1_x", "1_y", "1_z", "2_x", "2_y", "2_z", "3_x", "3_y", "3_z",
                                       "4_x", "4_y", "4_z", "5_x", "5_y", "5_z", "6_x", "6_y", "6_z", "7_x", "7_y", "7_z"};
inline const char* const ATTACHED_JOINT[] = {"attached_joint_0", "attached_joint_1", "attached_joint_2", "attached_joint_3",
                                             "attached_joint_4", "attached_joint_5", "attached_joint_6", "attached_joint_7"};

// A visitor V provides:
//   integer(name, int64_t)                     a plain integer field
//   count(name, int32_t)                       num_joints: must be within 0..MAX_JOINTS
//   real(name, double)
//   vec(name, const double*, n, suffixes)      a fixed-size vector, every entry used
//   joints(name, const double*, num_joints)    an array of MAX_JOINTS, the first num_joints used
//   text(name, const std::string&)
//   texts(name, const std::vector<std::string>&)   one per joint

// num_joints, then each per-joint array {name, values} in order.
struct JointArray {
  const char* name;
  const double* values;
};
template <class V>
void jointArrays(V& v, std::int32_t num_joints, std::initializer_list<JointArray> arrays) {
  v.count("num_joints", num_joints);
  for (const JointArray& a : arrays) v.joints(a.name, a.values, num_joints);
}

template <class V>
void visit(const gravcomp_lcm::lcmt_joint_state& m, V& v) {
  v.integer("utime", m.utime);
  jointArrays(v, m.num_joints, {{"position", m.position}, {"velocity", m.velocity}, {"torque", m.torque}});
  v.integer("run_id", m.run_id);  // last: the columns before it keep their places
}

template <class V>
void visit(const gravcomp_lcm::lcmt_accelerometer& m, V& v) {
  v.integer("utime", m.utime);
  v.integer("sensor_id", m.sensor_id);
  v.vec("specific_force", m.specific_force, 3, XYZ);
  v.real("magnitude", m.magnitude);
}

template <class V>
void visit(const gravcomp_lcm::lcmt_gyro& m, V& v) {
  v.integer("utime", m.utime);
  v.integer("sensor_id", m.sensor_id);
  v.vec("angular_velocity", m.angular_velocity, 3, XYZ);
}

template <class V>
void visit(const gravcomp_lcm::lcmt_torque_command& m, V& v) {
  v.integer("utime", m.utime);
  v.integer("state_utime", m.state_utime);
  jointArrays(v, m.num_joints, {{"torque", m.torque}});
  v.integer("run_id", m.run_id);  // last: the columns before it keep their places
}

template <class V>
void visit(const gravcomp_lcm::lcmt_controller_status& m, V& v) {
  v.integer("utime", m.utime);
  v.integer("state_utime", m.state_utime);
  v.integer("mode", m.mode);
  jointArrays(v, m.num_joints,
              {{"target", m.target}, {"position_error", m.position_error}, {"pd", m.pd}, {"sg", m.sg}, {"dg", m.dg},
               {"exact", m.exact}, {"total", m.total}});
  v.vec("gravity", m.gravity, 3, XYZ);
  v.real("sensor_age", m.sensor_age);
  v.vec("tool_position", m.tool_position, 3, XYZ);
  v.vec("tool_target", m.tool_target, 3, XYZ);
  v.integer("flags", m.flags);
  v.integer("rejected_nan", m.rejected_nan);
  v.integer("rejected_range", m.rejected_range);
  v.integer("rejected_size", m.rejected_size);
  v.integer("rejected_time", m.rejected_time);
  v.integer("longest_plant_gap", m.longest_plant_gap);
  v.joints("estimated_position", m.estimated_position, m.num_joints);  // appended last, as in the type
  v.integer("hold_pair", m.hold_pair);
  v.integer("hold_side", m.hold_side);
  v.real("payload_mass", m.payload_mass);
  v.vec("payload_com", m.payload_com, 3, XYZ);
  v.vec("payload_sigma", m.payload_sigma, 4, MXYZ);
  v.integer("payload_state", m.payload_state);
}

template <class V>
void visit(const gravcomp_lcm::lcmt_plant_truth& m, V& v) {
  v.integer("utime", m.utime);
  v.vec("base_position", m.base_position, 3, XYZ);
  v.vec("base_orientation", m.base_orientation, 4, WXYZ);
  v.vec("base_linear_velocity", m.base_linear_velocity, 3, XYZ);
  v.vec("base_angular_velocity", m.base_angular_velocity, 3, XYZ);
  // Appended fields last: the columns before them keep their places.
  jointArrays(v, m.num_joints, {{"hold_torque", m.hold_torque}, {"external_torque", m.external_torque}, {"link_position", m.link_position}});
  v.integer("num_attached", m.num_attached);
  v.vec("attached_mass", m.attached_mass, 8, SLOTS);
  v.vec("attached_com", m.attached_com, 24, SLOT_XYZ);
  for (int k = 0; k < 8; ++k) v.integer(ATTACHED_JOINT[k], m.attached_joint[k]);
}

template <class V>
void visit(const gravcomp_lcm::lcmt_robot_description& m, V& v) {
  v.integer("utime", m.utime);
  v.text("robot_name", m.robot_name);
  v.text("base_frame", m.base_frame);
  v.count("num_joints", m.num_joints);
  v.texts("joint_name", m.joint_names);
}

/// The first 8 bytes of an LCM message (big-endian): its type's fingerprint. `data` holds 8 bytes.
std::int64_t decodeHash(const void* data);

/// Decodes `data` into `m`. Returns "" when it decodes and uses exactly `size` bytes, else why not.
/// lcmt_robot_description is pre-checked by hand: LCM's generated decoder trusts its string lengths
/// and joint count (a garbage count would make it allocate gigabytes or throw).
std::string decodeExactly(gravcomp_lcm::lcmt_robot_description& m, const void* data, int size);

/// A message of an older version of the status or the truth (one written before fields were
/// appended; lcmtypes/legacy), decoded into the current type: the fields it lacks are zero, or
/// their "none" (no hold pair, no payload estimate). False when `data` is no such version.
bool fromOlderVersion(gravcomp_lcm::lcmt_controller_status& m, const void* data, int size);
bool fromOlderVersion(gravcomp_lcm::lcmt_plant_truth& m, const void* data, int size);
/// The other types have only ever had one version.
template <class T>
bool fromOlderVersion(T&, const void*, int) {
  return false;
}

template <class T>
std::string decodeExactly(T& m, const void* data, int size) {
  const int used = m.decode(data, 0, size);
  if (used < 0) {
    if (size >= 8 && decodeHash(data) != T::getHash()) {
      if (fromOlderVersion(m, data, size)) return "";
      return "not a " + std::string(T::getTypeName()) + " (fingerprint differs)";
    }
    return "does not decode as " + std::string(T::getTypeName());
  }
  if (used != size)
    return "decodes as " + std::string(T::getTypeName()) + " from " + std::to_string(used) + " of its " +
           std::to_string(size) + " bytes";
  return "";
}

}  // namespace gravcomp::logs
