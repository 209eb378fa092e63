#pragma once
// The runtime's parameters, plain data: read and range-checked from the
// controller file's `runtime:` section by config/controller_loader.hpp.
// Here, beside their loader, so that config never includes a runtime
// header; the runtime (command_guard, robot_state_machine) uses them.

namespace leggo::runtime {

/// The robot state machine (robot_state_machine.hpp).
struct StateMachineParams {
  double transition_time = 0.0;  ///< s to stand up or sit down
  double sit_height = 0.0;       ///< m, body above ground when sitting
  double estop_damping = 0.0;    ///< N·m·s/rad, joint damping in EStop
  double max_tilt = 0.0;         ///< rad, roll or pitch that stops the robot
  double joint_margin = 0.0;     ///< rad beyond a joint's range that stops the robot
};

/// The command guard (command_guard.hpp).
struct CommandLimits {
  double max_linear = 0.0;   ///< m/s, |(vx, vy)|
  double max_angular = 0.0;  ///< rad/s, |wz|
  double timeout = 0.0;      ///< s without a valid twist before the robot stops
};

}  // namespace leggo::runtime
