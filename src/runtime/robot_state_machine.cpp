#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::runtime {
namespace {
// Minimum-jerk blend 0 → 1 and its derivative: no velocity step at either end.
using model::minimumJerk;
using model::minimumJerkRate;
}  // namespace

const char* toString(RobotState s) {
  switch (s) {
    case RobotState::Idle: return "idle";
    case RobotState::StandingUp: return "standing_up";
    case RobotState::Standing: return "standing";
    case RobotState::Walking: return "walking";
    case RobotState::SittingDown: return "sitting_down";
    case RobotState::Degraded: return "degraded";
    case RobotState::EStop: return "estop";
  }
  return "unknown";
}

RobotStateMachine::RobotStateMachine(control::Controller& controller, const model::RobotModel& robot,
                                     const StateMachineParams& params)
    : controller_(controller), robot_(robot), params_(params) {}

void RobotStateMachine::requestStand() {
  if (state_ != RobotState::Idle) return;
  state_ = RobotState::StandingUp;
  phase_ = 0.0;
}

void RobotStateMachine::requestSit() {
  if (state_ != RobotState::Standing) return;
  state_ = RobotState::SittingDown;
  phase_ = 0.0;
}

void RobotStateMachine::estop(const char* reason) {
  state_ = RobotState::EStop;
  reason_ = reason;
}

void RobotStateMachine::reset() {
  if (state_ == RobotState::EStop) state_ = RobotState::Idle;
  reason_ = "";
}

plant::JointVector sittingPosture(const model::RobotModel& robot, double sit_height) {
  plant::JointVector q;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = robot.legs[static_cast<std::size_t>(i)];
    Eigen::Vector3d tip = leg.nominal_foothold;  // its x and y: the locomotion model's nominal foothold's
    tip.z() = -sit_height + robot.foot_radius;
    q.segment<3>(3 * i) = model::inverseKinematics(leg, tip).q;
  }
  return q;
}

plant::JointVector RobotStateMachine::sittingPosture() const { return runtime::sittingPosture(robot_, params_.sit_height); }

bool RobotStateMachine::unsafe(const plant::PlantState& s) {
  const Eigen::Vector3d up = s.imu.orientation * Eigen::Vector3d::UnitZ();
  if (std::acos(std::clamp(up.z(), -1.0, 1.0)) > params_.max_tilt) {
    estop("body tilted beyond the limit (fall)");
    return true;
  }
  for (int i = 0; i < model::kNumLegs; ++i) {
    for (int k = 0; k < 3; ++k) {
      const auto& lim = robot_.legs[static_cast<std::size_t>(i)].joints[static_cast<std::size_t>(k)];
      const double q = s.q[3 * i + k];
      if (!std::isfinite(q) || q < lim.min - params_.joint_margin || q > lim.max + params_.joint_margin) {
        estop("a joint left its range");
        return true;
      }
    }
  }
  return false;
}

void RobotStateMachine::crouch(const plant::PlantState& s, double height, double load_share, plant::JointCommand& out) {
  // Feet over their nominal footholds at the given body height, moving only
  // vertically in the body frame; the Tip Controller tracks them.
  const double rate = minimumJerkRate(phase_) / params_.transition_time;
  const double span = robot_.stance_height - params_.sit_height;
  const double sign = state_ == RobotState::StandingUp ? 1.0 : -1.0;
  for (int i = 0; i < model::kNumLegs; ++i) {
    auto& c = commands_[static_cast<std::size_t>(i)];
    c.desired.position = controller_.locomotionModel().nominalFoothold(i);
    c.desired.position.z() = -height + robot_.foot_radius;
    c.desired.velocity = Eigen::Vector3d(0.0, 0.0, -sign * span * rate);  // feet move down as the body rises
    c.desired.acceleration.setZero();
    c.signal = gait::Signal::Stance;
    c.progress = 0.5;
    qd_[static_cast<std::size_t>(i)] = s.qd.segment<3>(3 * i);
  }
  // The controller's own tip controller, ticked directly: the locomotion
  // clock stays out of the transition. estimateOnly() has measured the legs this tick.
  control::TipController& tip = controller_.tipController();
  tip.tick(commands_, controller_.measuredLegs(), qd_, Eigen::Vector3d::Zero(), load_share);
  for (int i = 0; i < model::kNumLegs; ++i) out.tau.segment<3>(3 * i) = tip.leg(i).tau;
}

void RobotStateMachine::tick(const plant::PlantState& s, const trajectory::Twist& twist, plant::JointCommand& out) {
  if (state_ != RobotState::EStop && state_ != RobotState::Idle) unsafe(s);
  const double dt = controller_.period();
  // The odometry runs whoever commands the joints.
  if (state_ != RobotState::Standing && state_ != RobotState::Walking && state_ != RobotState::Degraded) {
    controller_.estimateOnly(s);
  }
  switch (state_) {
    case RobotState::Idle:
      out.tau.setZero();
      return;
    case RobotState::EStop:
      out.tau = -params_.estop_damping * s.qd;
      return;
    case RobotState::StandingUp:
    case RobotState::SittingDown: {
      phase_ = std::min(1.0, phase_ + dt / params_.transition_time);
      const double u = minimumJerk(phase_);
      const double up = state_ == RobotState::StandingUp ? u : 1.0 - u;
      const double height = params_.sit_height + up * (robot_.stance_height - params_.sit_height);
      crouch(s, height, 1.0, out);  // the legs carry the whole robot throughout
      if (phase_ >= 1.0) state_ = state_ == RobotState::StandingUp ? RobotState::Standing : RobotState::Idle;
      return;
    }
    case RobotState::Standing:
    case RobotState::Walking:
      controller_.tick(s, twist, out);
      state_ = controller_.locomotionOutput().standing ? RobotState::Standing : RobotState::Walking;
      if (controller_.parkedLeg() >= 0) state_ = RobotState::Degraded;
      return;
    case RobotState::Degraded:
      controller_.tick(s, twist, out);
      return;
  }
}

}  // namespace leggo::runtime
