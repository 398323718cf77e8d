#pragma once
// Between the LCM messages and gravcomp::control: the controller app's whole job is to move
// values across this line. No control logic lives here.

#include <cstdint>

#include "gravcomp/control/controller.hpp"
#include "gravcomp_lcm/lcmt_controller_status.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "gravcomp_lcm/lcmt_torque_command.hpp"

namespace gravcomp::controller {

/// A view of the message's arrays, num_joints long (empty when the message cannot hold that many).
control::JointState jointStateOf(const gravcomp_lcm::lcmt_joint_state& message) noexcept;
/// The command answering the controller's last output; now_utime: the controller's clock.
void fillCommand(const control::Output& output, std::int64_t now_utime, gravcomp_lcm::lcmt_torque_command& command) noexcept;
/// Everything the output says, in the status message.
void fillStatus(const control::Controller& controller, std::int64_t now_utime, gravcomp_lcm::lcmt_controller_status& status) noexcept;

}  // namespace gravcomp::controller
