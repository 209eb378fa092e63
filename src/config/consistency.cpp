#include "leggo/config/consistency.hpp"

#include <cmath>
#include <sstream>

#include "leggo/config/config_error.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/gait/gait_support.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace leggo::config {
namespace {

[[noreturn]] void failAt(const std::string& file, const std::string& key, const std::string& message) {
  throw ConfigError(file, lineOfKey(file, key), key, message);
}

// The first leg that cannot put its foot at `tip` (body frame, foothold x/y).
int unreachableLeg(const model::RobotModel& robot, double z_offset, double height) {
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = robot.legs[static_cast<std::size_t>(i)];
    Eigen::Vector3d tip = leg.nominal_foothold;
    tip.z() = -height + robot.foot_radius + z_offset;
    if (model::inverseKinematics(leg, tip).status != model::IkStatus::Ok) return i;
  }
  return -1;
}

/// A swing apex `apex` above the footholds every leg reaches at stance height `height`.
void checkApexReach(const model::RobotModel& robot, double apex, double height, const std::string& file,
                    const std::string& key) {
  if (const int leg = unreachableLeg(robot, apex, height); leg >= 0) {
    std::ostringstream msg;
    msg << "a swing apex " << apex << " m above the foothold is out of "
        << model::kLegNames[static_cast<std::size_t>(leg)] << "'s reach at stance height " << height
        << " m (robot " << robot.source << ")";
    failAt(file, key, msg.str());
  }
}

}  // namespace

void checkConsistency(const model::RobotModel& robot, const gait::GaitTable& gaits, const std::string& gaits_file,
                      const control::ControllerParams& controller, const std::string& controller_file) {
  const auto& lp = controller.locomotion;
  const double height = lp.stance_height > 0.0 ? lp.stance_height : robot.stance_height;
  if (const int leg = unreachableLeg(robot, 0.0, height); leg >= 0) {
    std::ostringstream msg;
    msg << "a stance height of " << height << " m puts " << model::kLegNames[static_cast<std::size_t>(leg)]
        << "'s foot out of its reach inside the joint limits (robot " << robot.source << ")";
    failAt(controller_file, "locomotion.stance_height", msg.str());
  }
  checkApexReach(robot, lp.swing_height, height, controller_file, "locomotion.swing_height");
  checkApexReach(robot, lp.terrain.swing_height_max, height, controller_file, "terrain_adaptation.swing_height_max");
  std::array<Eigen::Vector2d, model::kNumLegs> feet;
  for (std::size_t i = 0; i < feet.size(); ++i) feet[i] = robot.legs[i].nominal_foothold.head<2>();
  for (const auto& g : gaits.gaits) {
    double phase = 0.0;
    const double margin = gait::staticStabilityMargin(g, feet, robot.body.com.head<2>(), &phase);
    if (!(margin > 0.0)) {
      std::ostringstream msg;
      msg.precision(3);
      msg << "at phase " << phase << " of the cycle the centre of mass is ";
      if (std::isinf(margin)) {
        msg << "over fewer than three feet";
      } else if (margin > -1e-9) {
        msg << "on an edge of the support polygon";
      } else {
        msg << "outside the support polygon by " << -margin << " m";
      }
      msg << " at the nominal stance of " << robot.source << ": the robot would tip over";
      failAt(gaits_file, "gaits." + g.name + ".offsets", msg.str());
    }
  }
}

}  // namespace leggo::config
