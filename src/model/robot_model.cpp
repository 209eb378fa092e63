#include "leggo/model/robot_model.hpp"

#include <cmath>

namespace leggo::model {

void LegModel::setMountYaw(double yaw) {
  mount_yaw_ = yaw;
  mount_cos_ = std::cos(yaw);
  mount_sin_ = std::sin(yaw);
}

double RobotModel::legMass() const {
  double m = 0.0;
  for (const auto& link : legs[0].inertia) m += link.mass;
  return m;
}

double RobotModel::totalMass() const {
  double m = body.mass;
  for (const auto& leg : legs)
    for (const auto& link : leg.inertia) m += link.mass;
  return m;
}

}  // namespace leggo::model
