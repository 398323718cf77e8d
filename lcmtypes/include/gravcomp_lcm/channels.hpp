// LCM channel names of the gravcomp apps, and the message type each one carries.
#pragma once

namespace gravcomp::channels {

inline constexpr const char* GRAVCOMP_JOINT_STATE = "GRAVCOMP_JOINT_STATE";  // lcmt_joint_state, plant
inline constexpr const char* GRAVCOMP_ACCEL = "GRAVCOMP_ACCEL";              // lcmt_accelerometer, plant
inline constexpr const char* GRAVCOMP_GYRO = "GRAVCOMP_GYRO";                // lcmt_gyro, plant
inline constexpr const char* GRAVCOMP_COMMAND = "GRAVCOMP_COMMAND";          // lcmt_torque_command, controller
inline constexpr const char* GRAVCOMP_STATUS = "GRAVCOMP_STATUS";            // lcmt_controller_status, controller
inline constexpr const char* GRAVCOMP_TRUTH = "GRAVCOMP_TRUTH";              // lcmt_plant_truth, plant
inline constexpr const char* GRAVCOMP_DESCRIPTION = "GRAVCOMP_DESCRIPTION";  // lcmt_robot_description, plant

}  // namespace gravcomp::channels
