#include "leggo/control/controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace leggo::control {
namespace {

/// The closed-loop controller raises the step frequency for a command the
/// asked-for one cannot walk and ends its swings on the contacts it
/// detects; the paper's walks at the frequency it is given, on the clock.
locomotion::LocomotionParams locomotionParams(const ControllerParams& params) {
  locomotion::LocomotionParams p = params.locomotion;
  p.adapt_frequency = params.mode == ControllerMode::ClosedLoop;
  p.adapt_terrain = params.mode == ControllerMode::ClosedLoop;
  return p;
}

}  // namespace

Controller::Controller(const model::RobotModel& robot, const ControllerParams& params,
                       const gait::GaitTable& gaits, std::string_view gait)
    : robot_(robot), params_(params), loco_model_(robot, locomotionParams(params), gaits),
      loco_data_(loco_model_, gait),
      tip_(robot, params.tip),
      contact_model_(robot, params.contact, 1.0 / params.control_rate),
      contact_data_(contact_model_),
      estimator_model_(robot, params.estimator, 1.0 / params.control_rate),
      health_model_(robot, params.health, 1.0 / params.control_rate) {}

BodyWrench Controller::bodyFeedback() const {
  if (params_.mode != ControllerMode::ClosedLoop) return BodyWrench{};
  // Height feedback only on a support of three feet or more.
  const BodyEstimate& e = estimator_data_.body;
  const double target = loco_model_.stanceHeight();
  return control::bodyFeedback(params_.body_feedback, e, e.contact_legs >= 3 ? e.height : target, target, loco_.applied);
}

plant::JointVector Controller::standingPosture() const {
  plant::JointVector q;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto ik = model::inverseKinematics(robot_.legs[static_cast<std::size_t>(i)], loco_model_.nominalFoothold(i));
    q.segment<3>(3 * i) = ik.q;
  }
  return q;
}

void Controller::sense(const plant::PlantState& state) {
  measureLegs(robot_, state.q, measured_);
  detectContacts(contact_model_, contact_data_, state, measured_, phase_);
  estimateState(estimator_model_, estimator_data_, state, measured_, contact_data_.legs);
}

void Controller::observe(const plant::PlantState& state) {
  phase_.fill(gait::Signal::Stance);
  sense(state);
}

void Controller::tick(const plant::PlantState& state, const trajectory::Twist& command, plant::JointCommand& out) {
  // The closed loop walks the command corrected back to its heading and track.
  const trajectory::Twist walked =
      params_.mode == ControllerMode::ClosedLoop
          ? holdTrack(params_.track_hold, track_, estimator_data_.body, command, loco_.limit.scale, period())
          : command;
  locomotion::setTwist(loco_data_, walked);
  // Last tick's contacts (the detector runs on this tick's measurement below).
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    locomotion::setFoot(loco_data_, i, contact_data_.legs[k].contact, measured_[k].tip);
  }
  locomotion::setVertical(loco_data_, estimator_data_.body.orientation.inverse() * Eigen::Vector3d::UnitZ());
  locomotion::tick(loco_model_, loco_data_, period(), loco_);
  // The commanded body acceleration (the twist ramp's rate) for the stance forces.
  const Eigen::Vector3d acceleration(loco_.applied_rate.vx, loco_.applied_rate.vy, 0.0);

  // The contact detector's prior: stance where the gait has the foot down,
  // by the clock or (terrain adaptation) by contact; a foot reaching for
  // ground the clock says is there is expected down, though not loaded.
  for (std::size_t i = 0; i < phase_.size(); ++i) {
    const bool clock_stance =
        !loco_data_.standing && loco_data_.generator.leg(static_cast<int>(i)).signal == gait::Signal::Stance;
    phase_[i] = clock_stance ? gait::Signal::Stance : loco_.legs[i].signal;
  }
  sense(state);
  updateLegHealth(health_model_, health_data_, state, sent_, asked_rate_);

  for (std::size_t i = 0; i < commands_.size(); ++i) {
    const auto& leg = loco_.legs[i];
    commands_[i] = {leg.tip, leg.signal, leg.progress};
    qd_[i] = state.qd.segment<3>(static_cast<Eigen::Index>(3 * i));
  }
  tip_.tick(commands_, measured_, qd_, acceleration, 1.0, bodyFeedback());
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.tau.segment<3>(3 * i) = tip_.leg(i).tau;
    // The joint rates this tick's foot motion asks for, for the frozen-encoder
    // check next tick; no faster than the joints can go (near a singularity
    // J⁻¹ asks for anything).
    const Eigen::Vector3d rate = measured_[k].jacobian.partialPivLu().solve(loco_.legs[k].tip.velocity);
    for (int j = 0; j < 3; ++j) {
      const double top = robot_.legs[k].joints[static_cast<std::size_t>(j)].max_speed;
      asked_rate_[3 * i + j] = std::isfinite(rate[j]) ? std::clamp(rate[j], -top, top) : 0.0;
    }
  }
  sent_ = out.tau;
}

}  // namespace leggo::control
