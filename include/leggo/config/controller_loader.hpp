#pragma once
// Loads controller parameters (config/controller.yaml). Throws ConfigError
// naming file, line and key for any invalid value.

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/control/controller_params.hpp"

namespace leggo::config {

/// The robot's safety and command limits for `leggo serve` (the `runtime:`
/// section), plain numbers: the runtime layer's state machine and command
/// guard are built from them by the application.
struct RuntimeSettings {
  double transition_time = 0.0;  ///< s to stand up or sit down
  double sit_height = 0.0;       ///< m, body above ground when sitting
  double estop_damping = 0.0;    ///< N·m·s/rad, joint damping in EStop
  double max_tilt = 0.0;         ///< rad, roll or pitch that stops the robot
  double joint_margin = 0.0;     ///< rad beyond a joint's range that stops the robot
  double max_linear_speed = 0.0; ///< m/s, |(vx, vy)| of cmd_vel, clamped beyond
  double max_yaw_rate = 0.0;     ///< rad/s, |wz| of cmd_vel, clamped beyond
  double command_timeout = 0.0;  ///< s without a valid twist before the robot stops
  double takeover_after = 0.0;   ///< s of silence before another cmd_vel writer may take over
};

/// The controller file: the controller's parameters and the runtime's limits.
struct ControllerConfig : control::ControllerParams {
  RuntimeSettings runtime;
};

ControllerConfig loadController(const std::string& path);
ControllerConfig loadControllerFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
