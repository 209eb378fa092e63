#pragma once
// Loads controller parameters (config/controller.yaml). Throws ConfigError
// naming file, line and key for any invalid value.

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/config/overrides.hpp"
#include "leggo/control/controller_params.hpp"
#include "leggo/config/runtime_params.hpp"

namespace leggo::config {

/// `leggo serve`'s safety and command limits (the `runtime:` section).
struct RuntimeSettings {
  runtime::StateMachineParams machine;
  runtime::CommandLimits command;
  double takeover_after = 0.0;  ///< s of silence before another cmd_vel writer may take over
  int driver_timeout_periods = 0;  ///< control periods a hardware driver's state may age before an e-stop
  double path_speed = 0.0;      ///< m/s along a goal or plan that arrives over DDS
  double goal_tolerance = 0.0;  ///< m, arrived within this of its last point
};

/// The controller file: the controller's parameters and the runtime's limits.
struct ControllerConfig : control::ControllerParams {
  RuntimeSettings runtime;
};

class Section;  // yaml_section.hpp

/// A `mode` key (the controller file's, or a scenario's overriding it):
/// `paper` or `closed_loop`; anything else fails at the key and its line.
control::ControllerMode readControllerMode(Section& section, const std::string& description);
/// `key` of `section`: linear_kf or invariant_ekf (else a ConfigError naming the two).
control::EstimatorFilter readEstimatorFilter(Section& section, const std::string& key, const std::string& description);

/// With `overrides` (a scenario's controller_overrides) set over the file's
/// values; an error at an overridden key names the override's file and line.
ControllerConfig loadController(const std::string& path, const Overrides& overrides = {});
ControllerConfig loadControllerFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
