#include "leggo/control/controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "leggo/control/perceived_ground.hpp"
#include "leggo/gait/five_leg_gaits.hpp"
#include "leggo/model/math.hpp"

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
    : robot_(robot), joint_speeds_(robot), params_(params), gaits_(gait::withFiveLegGaits(gaits)),
      loco_model_(robot, locomotionParams(params), gaits_),
      loco_data_(loco_model_, gait),
      tip_(robot, params.tip),
      contact_model_(robot, params.contact, 1.0 / params.control_rate),
      contact_data_(contact_model_),
      estimator_model_(robot, params.estimator, 1.0 / params.control_rate),
      health_model_(robot, params.health, 1.0 / params.control_rate) {
  for (int i = 0; i < model::kNumLegs; ++i)
    five_leg_gait_[static_cast<std::size_t>(i)] = loco_model_.gaitIndex(gait::fiveLegGaitName(i));
}

void Controller::parkNewlyFailedLeg() {
  if (parked_ >= 0 || health_data_.failed_legs == 0 || !params_.health.react ||
      params_.mode != ControllerMode::ClosedLoop) {
    return;
  }
  for (int i = 0; i < model::kNumLegs && parked_ < 0; ++i)
    if (health_data_.legs[static_cast<std::size_t>(i)].failed) parked_ = i;
  locomotion::setGait(loco_model_, loco_data_, five_leg_gait_[static_cast<std::size_t>(parked_)]);
  park_from_ = loco_.legs[static_cast<std::size_t>(parked_)].tip.position;
  park_to_ = loco_model_.nominalFoothold(parked_) + params_.health.park_lift * Eigen::Vector3d::UnitZ();
  park_elapsed_ = 0.0;
  // The body moves over the five feet left: towards the centre of their
  // nominal footholds, away from the parked one (level, in the body frame).
  Eigen::Vector3d six = Eigen::Vector3d::Zero(), five = Eigen::Vector3d::Zero();
  for (int i = 0; i < model::kNumLegs; ++i) {
    six += loco_model_.nominalFoothold(i) / model::kNumLegs;
    if (i != parked_) five += loco_model_.nominalFoothold(i) / (model::kNumLegs - 1);
  }
  body_shift_ = params_.health.park_body_shift * (five - six);
  body_shift_.z() = 0.0;
}

// The parked leg's foot goes from where it was to its park over park_time
// on a minimum-jerk blend, and is held there; it is never in stance, so the
// stance forces and the contact prior leave it out.
void Controller::commandParkedLeg() {
  if (parked_ < 0) return;
  const auto k = static_cast<std::size_t>(parked_);
  park_elapsed_ += period();
  const Eigen::Vector3d span = park_to_ - park_from_;
  const double T = params_.health.park_time;
  const double u = std::min(1.0, park_elapsed_ / T);
  const double s = model::minimumJerk(u);
  const double ds = u < 1.0 ? model::minimumJerkRate(u) / T : 0.0;
  const double dds = u < 1.0 ? model::minimumJerkAcceleration(u) / (T * T) : 0.0;
  locomotion::LegOutput& leg = loco_.legs[k];
  leg.tip.position = park_from_ + s * span;
  leg.tip.velocity = ds * span;
  leg.tip.acceleration = dds * span;
  leg.signal = gait::Signal::Midswing;
  leg.progress = 0.5;
  leg.swing_progress = 0.5;
  // The body shifts on the same blend: every other foot moves back by it
  // (stance feet push the body over, swing feet land where it will be).
  shift_now_ = s * body_shift_;
  for (int i = 0; i < model::kNumLegs; ++i) {
    if (i == parked_) continue;
    locomotion::TipState& tip = loco_.legs[static_cast<std::size_t>(i)].tip;
    tip.position -= shift_now_;
    tip.velocity -= ds * body_shift_;
    tip.acceleration -= dds * body_shift_;
  }
}

BodyWrench Controller::bodyFeedback() const {
  if (params_.mode != ControllerMode::ClosedLoop) return BodyWrench{};
  // Posed to a walk plane, the body stands its stance height along the
  // plane's normal, which is that height times the tilt's cosine along the
  // vertical (what the estimate's height is measured along).
  const BodyEstimate& e = estimate();
  const double target = loco_model_.stanceHeight() * loco_.posed_normal.z();
  // Height feedback only on a support of three feet or more.
  return control::bodyFeedback(params_.body_feedback, e, e.contact_legs >= 3 ? e.height : target, target, loco_.applied,
                               loco_.posed_normal);
}

plant::JointVector Controller::standingPosture() const {
  plant::JointVector q;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto ik = model::inverseKinematics(robot_.legs[static_cast<std::size_t>(i)], loco_model_.nominalFoothold(i));
    q.segment<3>(3 * i) = ik.q;
  }
  return q;
}

void Controller::updateContactsAndEstimate(const plant::PlantState& state) {
  measureLegs(robot_, state.q, measured_);
  detectContacts(contact_model_, contact_data_, state, measured_, phase_);
  if (params_.estimator.filter == EstimatorFilter::InvariantEkf) {
    estimateInvariant(estimator_model_, ekf_data_, state, measured_, contact_data_.legs);
  } else {
    estimateState(estimator_model_, estimator_data_, state, measured_, contact_data_.legs);
  }
  recordOdometry(params_.localization, localizer_, state.time, estimate());
  map_estimate_ = inMap(localizer_, estimate());
}

void Controller::setHeightScan(const plant::HeightScan& scan, double now) {
  if (!perceiving() || scan.stamp < 0.0 || scan.stamp <= map_.stamp) return;
  const BodyEstimate& body = estimate();
  const Eigen::Vector3d then = body.position - body.velocity * std::max(0.0, now - scan.stamp);
  updateElevationMap({params_.perception.resolution}, map_, scan, then, body.orientation);
}

CorrectionResult Controller::correctPose(const PoseCorrection& correction, double now) {
  const CorrectionResult result = fuseCorrection(params_.localization, localizer_, correction, now);
  map_estimate_ = inMap(localizer_, estimate());
  return result;
}

void Controller::setMapPose(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance) {
  setMapTransform(localizer_, estimate(), pose, covariance);
  map_estimate_ = inMap(localizer_, estimate());
}

PathError Controller::setPath(std::span<const Waypoint> points, double speed, double goal_tolerance) {
  const PathError error = control::setPath(path_, points, speed, goal_tolerance);
  // The track hold rests while the path is followed, and starts afresh after it.
  if (error == PathError::None) track_ = TrackHoldData{};
  return error;
}

void Controller::estimateOnly(const plant::PlantState& state) {
  phase_.fill(gait::Signal::Stance);
  estimate_only_ = true;
  updateContactsAndEstimate(state);
}

void Controller::tick(const plant::PlantState& state, const trajectory::Twist& command, plant::JointCommand& out) {
  // A path, when one is followed, asks the twist; otherwise the closed loop
  // walks the command corrected back to its heading and track.
  const bool following = path_.active;
  // Both steer by the body's pose in the map (the odometry until a map pose is set).
  const trajectory::Twist asked =
      following ? followPath(params_.path_follower, path_, map_estimate_, period()) : command;
  const trajectory::Twist walked =
      params_.mode == ControllerMode::ClosedLoop && !following
          ? holdTrack(params_.track_hold, track_, map_estimate_, asked, loco_.limit.scale, period())
          : asked;
  locomotion::setTwist(loco_data_, walked);
  // Last tick's contacts (the detector runs on this tick's measurement below).
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // The engine plans in its own frame, before the body shift (commandParkedLeg()).
    locomotion::setFoot(loco_data_, i, contact_data_.legs[k].contact, measured_[k].tip + shift_now_);
  }
  locomotion::setVertical(loco_data_, estimate().orientation.inverse() * Eigen::Vector3d::UnitZ());
  if (perceiving() && map_.scans > 0)
    perceiveFootholds(params_.perception, map_, estimate(), shift_now_, robot_.foot_radius, loco_model_, loco_data_);
  parkNewlyFailedLeg();
  locomotion::tick(loco_model_, loco_data_, period(), loco_);
  commandParkedLeg();
  // The commanded body acceleration (the twist ramp's rate) for the stance forces.
  const Eigen::Vector3d acceleration(loco_.applied_rate.vx, loco_.applied_rate.vy, 0.0);

  // The contact detector's prior: stance where the gait has the foot down,
  // by the clock or (terrain adaptation) by contact; a foot reaching for
  // ground the clock says is there is expected down, though not loaded.
  for (std::size_t i = 0; i < phase_.size(); ++i) {
    const bool clock_stance =
        !loco_data_.standing && loco_data_.generator.leg(static_cast<int>(i)).signal == gait::Signal::Stance;
    phase_[i] = clock_stance && static_cast<int>(i) != parked_ ? gait::Signal::Stance : loco_.legs[i].signal;
  }
  updateContactsAndEstimate(state);
  if (estimate_only_) {
    // Something else commanded the joints until now (standing up, or the
    // start): the monitor starts from what the drives measure.
    primeLegHealth(health_data_, state);
    sent_ = state.tau;
    asked_rate_.setZero();
    estimate_only_ = false;
  }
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
      const double top = joint_speeds_.maxSpeed(i, j, state.q[3 * i + j]);
      asked_rate_[3 * i + j] = std::isfinite(rate[j]) ? std::clamp(rate[j], -top, top) : 0.0;
    }
  }
  sent_ = out.tau;
}

}  // namespace leggo::control
