#pragma once
// Each foot where the measured joints put it, and the leg's Jacobian there
// (body frame): computed once per tick by the controller and shared by the
// contact detector, the state estimator and the Tip Controller.

#include <array>

#include "leggo/model/leg_kinematics.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

struct MeasuredLeg {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();           ///< m, body frame
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();  ///< d tip / dq at the measured joints
};
using MeasuredLegs = std::array<MeasuredLeg, model::kNumLegs>;

inline void measureLegs(const model::RobotModel& robot, const plant::JointVector& q, MeasuredLegs& out) {
  for (std::size_t i = 0; i < out.size(); ++i)
    model::tipPositionAndJacobian(robot.legs[i], q.segment<3>(static_cast<Eigen::Index>(3 * i)), out[i].tip,
                                  out[i].jacobian);
}

}  // namespace leggo::control
