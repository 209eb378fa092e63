#include "leggo/control/controller.hpp"

namespace leggo::control {

Controller::Controller(const model::RobotModel& robot, const ControllerParams& params,
                       const gait::GaitTable& gaits, std::string_view gait)
    : robot_(robot), params_(params), engine_(robot, params.locomotion, gaits, gait), tip_(robot, params.tip) {}

plant::JointVector Controller::standingPosture() const {
  plant::JointVector q;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto ik = model::inverseKinematics(robot_.legs[static_cast<std::size_t>(i)], engine_.nominalFoothold(i));
    q.segment<3>(3 * i) = ik.q;
  }
  return q;
}

void Controller::tick(const plant::PlantState& state, const trajectory::Twist& command, plant::JointCommand& out) {
  const double dt = period();
  engine_.setTwist(command);
  engine_.tick(dt, loco_);

  // The commanded body acceleration (from the twist ramp) for the stance forces.
  const Eigen::Vector3d acceleration((loco_.applied.vx - last_applied_.vx) / dt,
                                     (loco_.applied.vy - last_applied_.vy) / dt, 0.0);
  last_applied_ = loco_.applied;

  for (std::size_t i = 0; i < commands_.size(); ++i) {
    const auto& leg = loco_.legs[i];
    commands_[i] = {leg.tip, leg.signal, leg.progress};
    q_[i] = state.q.segment<3>(static_cast<Eigen::Index>(3 * i));
    qd_[i] = state.qd.segment<3>(static_cast<Eigen::Index>(3 * i));
  }
  tip_.tick(commands_, q_, qd_, acceleration);
  for (int i = 0; i < model::kNumLegs; ++i) out.tau.segment<3>(3 * i) = tip_.leg(i).tau;
}

}  // namespace leggo::control
