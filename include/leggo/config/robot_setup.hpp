#pragma once
// What a running robot is made of, from its files: the robot description,
// the gait table, the controller's parameters (with the gait and step
// frequency it starts with) and the runtime's settings. A simulated
// scenario adds its plant to it (experiment/scenario.hpp); the serve loop
// that would run the real robot needs nothing more (runtime/serve_loop.hpp).

#include <optional>
#include <string>

#include "leggo/config/controller_loader.hpp"
#include "leggo/control/controller_params.hpp"
#include "leggo/gait/gait_table.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::config {

/// The files a robot is loaded from, and the choices made on top of them.
struct RobotFiles {
  std::string robot;       ///< robot description (config/robots/*.yaml)
  std::string controller;  ///< controller parameters, runtime section included (config/controller.yaml)
  std::string gaits;       ///< gait table (config/gaits.yaml)
  std::string gait = "tripod";
  double step_frequency = 0.0;  ///< Hz; 0: the controller file's locomotion.step_frequency
  std::optional<control::ControllerMode> mode;        ///< unset: the controller file's
  std::optional<control::EstimatorFilter> estimator;  ///< unset: the controller file's
  /// Who chose `gait` and `step_frequency`, for error messages (a scenario
  /// file; empty: the controller file).
  std::string source;
  Overrides controller_overrides;  ///< set over the controller file's values (a scenario's)
};

struct RobotSetup {
  model::RobotModel robot;
  gait::GaitTable gaits;
  control::ControllerParams params;  ///< the gait's step frequency in params.locomotion
  RuntimeSettings runtime;           ///< leggo serve's limits, from the controller file
  std::string gait;                  ///< the gait it starts in
};

/// Loads and checks the three files against each other and the choices
/// (an unknown gait, a step frequency outside the controller's range):
/// config::ConfigError naming file, line and key.
RobotSetup loadRobotSetup(const RobotFiles& files);

}  // namespace leggo::config
