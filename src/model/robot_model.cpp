#include "leggo/model/robot_model.hpp"

namespace leggo::model {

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
