#pragma once
// The runtime's parameters from the controller file's `runtime:` section
// (config::RuntimeSettings, read and range-checked by the loader).

#include "leggo/config/controller_loader.hpp"
#include "leggo/runtime/command_guard.hpp"
#include "leggo/runtime/robot_state_machine.hpp"

namespace leggo::runtime {

inline StateMachineParams stateMachineParams(const config::RuntimeSettings& r) {
  return {r.transition_time, r.sit_height, r.estop_damping, r.max_tilt, r.joint_margin};
}

inline CommandLimits commandLimits(const config::RuntimeSettings& r) {
  return {r.max_linear_speed, r.max_yaw_rate, r.command_timeout};
}

}  // namespace leggo::runtime
