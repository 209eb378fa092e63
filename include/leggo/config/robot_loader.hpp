#pragma once
// Loads a robot description (config/robots/*.yaml) into the core model,
// validating every key. Throws ConfigError; never returns a half-built model.

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::config {

model::RobotModel loadRobot(const std::string& path);
/// Same, from text already in memory; `name` stands in for the file in messages.
model::RobotModel loadRobotFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
