#pragma once
// The shipped robot description, loaded once per test binary.
#include <string>

#include "leggo/config/robot_loader.hpp"

namespace leggo::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(LEGGO_SOURCE_DIR) + "/" + relative;
}

inline const model::RobotModel& bruce() {
  static const model::RobotModel robot = config::loadRobot(sourcePath("config/robots/bruce.yaml"));
  return robot;
}

}  // namespace leggo::test
