#include "leggo/config/robot_setup.hpp"

#include <sstream>

#include "leggo/config/config_error.hpp"
#include "leggo/config/consistency.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"

namespace leggo::config {

RobotSetup loadRobotSetup(const RobotFiles& files) {
  RobotSetup setup;
  setup.robot = loadRobot(files.robot);
  setup.gaits = loadGaits(files.gaits);
  const ControllerConfig controller = loadController(files.controller, files.controller_overrides);
  setup.params = controller;
  if (files.mode) setup.params.mode = *files.mode;
  if (files.estimator) setup.params.estimator.filter = *files.estimator;
  setup.runtime = controller.runtime;
  setup.gait = files.gait;
  const std::string& chooser = files.source.empty() ? files.controller : files.source;
  if (setup.gaits.find(files.gait) == nullptr) {
    std::string names;
    for (const auto& g : setup.gaits.gaits) names += (names.empty() ? "" : ", ") + g.name;
    throw ConfigError(chooser, 0, "gait", "'" + files.gait + "' is not in " + files.gaits + " (" + names + ")");
  }
  auto& lp = setup.params.locomotion;
  const double frequency = files.step_frequency > 0.0 ? files.step_frequency : lp.step_frequency;
  if (frequency < lp.min_frequency || frequency > lp.max_frequency) {
    std::ostringstream msg;
    msg << frequency << " Hz is outside the controller's [" << lp.min_frequency << ", " << lp.max_frequency << "] Hz";
    throw ConfigError(chooser, 0, "step_frequency", msg.str());
  }
  checkConsistency(setup.robot, setup.gaits, files.gaits, setup.params, files.controller);
  lp.step_frequency = frequency;
  return setup;
}

}  // namespace leggo::config
