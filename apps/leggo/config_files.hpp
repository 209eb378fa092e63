#pragma once
// The three configuration files most subcommands take (--robot, --gaits,
// --controller), loaded with their defaults.

#include <string>

#include "default_paths.hpp"
#include "leggo/config/consistency.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"

namespace leggo::app {

struct ConfigFiles {
  std::string robot, gaits, controller;  ///< empty: the defaults
};

struct Configuration {
  model::RobotModel robot;
  gait::GaitTable gaits;
  config::ControllerConfig controller;
};

/// Throws config::ConfigError naming file, line and key.
inline Configuration loadConfiguration(const ConfigFiles& files) {
  Configuration c;
  c.robot = config::loadRobot(fileOrDefault(files.robot, "config/robots/bruce.yaml"));
  const std::string gaits = fileOrDefault(files.gaits, "config/gaits.yaml");
  const std::string controller = fileOrDefault(files.controller, "config/controller.yaml");
  c.gaits = config::loadGaits(gaits);
  c.controller = config::loadController(controller);
  config::checkConsistency(c.robot, c.gaits, gaits, c.controller, controller);
  return c;
}

}  // namespace leggo::app
