#pragma once
// Checks across the three configuration files, after each has passed its
// own: a controller whose stance or swing height the robot's legs cannot
// reach, or a gait whose support polygon does not hold the robot up at the
// nominal stance, is rejected with the file, key and line at fault.

#include <string>

#include "leggo/config/controller_loader.hpp"
#include "leggo/gait/gait_table.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::config {

/// Throws ConfigError. `gaits_file` and `controller_file` are the files the
/// table and parameters came from (the robot knows its own).
void checkConsistency(const model::RobotModel& robot, const gait::GaitTable& gaits, const std::string& gaits_file,
                      const control::ControllerParams& controller, const std::string& controller_file);

}  // namespace leggo::config
