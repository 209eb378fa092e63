#include "leggo/locomotion/locomotion_engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "leggo/trajectory/stance_motion.hpp"

namespace leggo::locomotion {
namespace {

using trajectory::flowStance;
using trajectory::stanceAcceleration;
using trajectory::stanceVelocity;

bool finite(const Twist& t) { return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.wz); }

Twist scaled(const Twist& t, double k) { return {t.vx * k, t.vy * k, t.wz * k}; }

}  // namespace

const char* toString(Limiter l) {
  switch (l) {
    case Limiter::None: return "none";
    case Limiter::Workspace: return "workspace";
    case Limiter::JointSpeed: return "joint_speed";
    case Limiter::Invalid: return "invalid";
  }
  return "unknown";
}

LocomotionEngine::LocomotionEngine(const model::RobotModel& robot, const LocomotionParams& params,
                                   const gait::GaitTable& gaits, std::string_view initial_gait)
    : robot_(robot),
      params_(params),
      gaits_(gaits),
      gait_(gaits.find(initial_gait)),
      frequency_(std::clamp(params.step_frequency, params.min_frequency, params.max_frequency)) {
  if (gait_ == nullptr) throw std::invalid_argument("unknown gait '" + std::string(initial_gait) + "'");
  const double stance_height = params.stance_height > 0.0 ? params.stance_height : robot.stance_height;
  for (int i = 0; i < model::kNumLegs; ++i) {
    auto& n = nominal_[static_cast<std::size_t>(i)];
    n = robot.legs[static_cast<std::size_t>(i)].nominal_foothold;
    n.z() = -stance_height + robot.foot_radius;
    legs_[static_cast<std::size_t>(i)].tip.position = n;
  }
  capability_ = model::analyseCapability(robot);
  for (const auto& g : gaits.gaits) {
    model::CapabilityOptions options;
    options.duty_factor = g.duty_factor;
    joint_speed_limit_.push_back(model::analyseCapability(robot, options).speed.top_speed);
  }
}

bool LocomotionEngine::setGait(std::string_view name) {
  const gait::GaitSpec* g = gaits_.find(name);
  if (g == nullptr) return false;
  gait_ = g;
  if (!standing_) generator_.setGait(*g, params_.transition_cycles);
  return true;
}

void LocomotionEngine::setFrequency(double hz) {
  if (!std::isfinite(hz)) return;
  frequency_ = std::clamp(hz, params_.min_frequency, params_.max_frequency);
  if (!standing_) generator_.setFrequency(frequency_, params_.frequency_rate);
}

CommandLimit LocomotionEngine::limitTwist(const Twist& requested, int gait_index,
                                          double frequency) const {
  CommandLimit out;
  out.requested = requested;
  if (!finite(requested)) {
    out.limiter = Limiter::Invalid;
    out.scale = 0.0;
    return out;  // limited stays zero: a NaN command stops the robot
  }
  const double beta = gaits_.gaits[static_cast<std::size_t>(gait_index)].duty_factor;
  const double stance_time = beta / frequency;
  const double top = params_.speed_margin * jointSpeedLimit(gait_index);
  double worst_workspace = 0.0, worst_speed = 0.0;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& ws = capability_.workspace[static_cast<std::size_t>(i)];
    // Stance tip velocity at the nominal foothold, and the stance's travel.
    const Eigen::Vector3d u = -stanceVelocity(requested, nominal_[static_cast<std::size_t>(i)]);
    const double ex = stance_time * u.x() / (params_.stride_margin * ws.length());
    const double ey = stance_time * u.y() / (params_.stride_margin * ws.lateralLength());
    worst_workspace = std::max(worst_workspace, std::hypot(ex, ey));
    worst_speed = std::max(worst_speed, std::hypot(u.x(), u.y()) / top);
  }
  double k = 1.0;
  if (worst_workspace > 1.0) {
    k = 1.0 / worst_workspace;
    out.limiter = Limiter::Workspace;
  }
  if (worst_speed * k > 1.0) {
    k = 1.0 / worst_speed;
    out.limiter = Limiter::JointSpeed;
  }
  out.scale = k;
  out.limited = scaled(requested, k);
  return out;
}

void LocomotionEngine::rampTwist(const Twist& target, double dt) {
  // Linear velocity moves towards the target along a straight line in (vx, vy).
  const double dvx = target.vx - applied_.vx, dvy = target.vy - applied_.vy;
  const double dv = std::hypot(dvx, dvy);
  const double max_dv = params_.linear_acceleration * dt;
  if (dv <= max_dv) {
    applied_.vx = target.vx;
    applied_.vy = target.vy;
  } else {
    applied_.vx += dvx * (max_dv / dv);
    applied_.vy += dvy * (max_dv / dv);
  }
  const double max_dw = params_.angular_acceleration * dt;
  applied_.wz += std::clamp(target.wz - applied_.wz, -max_dw, max_dw);
}

void LocomotionEngine::predictTwist(double horizon, Twist& twist, Twist& rate) const {
  const Twist& goal = limit_.limited;
  twist = goal;
  rate = Twist{};
  const double dvx = goal.vx - applied_.vx, dvy = goal.vy - applied_.vy;
  const double dv = std::hypot(dvx, dvy);
  const double reach_v = params_.linear_acceleration * horizon;
  if (dv > reach_v) {
    twist.vx = applied_.vx + dvx * (reach_v / dv);
    twist.vy = applied_.vy + dvy * (reach_v / dv);
    rate.vx = dvx / dv * params_.linear_acceleration;
    rate.vy = dvy / dv * params_.linear_acceleration;
  }
  const double dw = goal.wz - applied_.wz;
  const double reach_w = params_.angular_acceleration * horizon;
  if (std::abs(dw) > reach_w) {
    twist.wz = applied_.wz + std::copysign(reach_w, dw);
    rate.wz = std::copysign(params_.angular_acceleration, dw);
  }
}

trajectory::SwingTarget LocomotionEngine::touchdownTarget(int leg, const gait::LegTiming& timing,
                                                          const Eigen::Vector3d* frozen_position) const {
  // Land where the coming stance passes the nominal foothold at its midpoint:
  // the nominal foothold run back through half a stance (for a straight walk,
  // the nominal foothold plus half the stride), with the twist the ramp will
  // have reached at touchdown, so that a constant command needs no replanning.
  const double time_left =
      timing.swing_rate > 0.0 ? (1.0 - timing.swing_progress) / timing.swing_rate : 0.0;
  Twist twist, rate;
  predictTwist(time_left, twist, rate);
  trajectory::SwingTarget target;
  const Eigen::Vector3d& nominal = nominal_[static_cast<std::size_t>(leg)];
  target.touchdown.position =
      frozen_position != nullptr ? *frozen_position : flowStance(twist, nominal, -0.5 * timing.stance_duration);
  target.touchdown.velocity = stanceVelocity(twist, target.touchdown.position);
  target.touchdown.acceleration =
      stanceAcceleration(twist, rate, target.touchdown.position, target.touchdown.velocity);
  target.swing_height = params_.swing_height;
  return target;
}

void LocomotionEngine::updateLeg(int i, double dt, const Twist& twist_rate) {
  auto& leg = legs_[static_cast<std::size_t>(i)];
  const gait::LegTiming& t = generator_.leg(i);
  auto stanceTip = [&](const Eigen::Vector3d& p) {
    TipState s;
    s.position = p;
    s.velocity = stanceVelocity(applied_, p);
    s.acceleration = stanceAcceleration(applied_, twist_rate, p, s.velocity);
    return s;
  };

  if (t.lifted_off) {
    // Stance up to the instant of liftoff, then a swing planned from there.
    const TipState start = stanceTip(flowStance(applied_, leg.tip.position, t.event_fraction * dt));
    const double s_event = std::max(0.0, t.swing_progress - t.swing_rate * dt * (1.0 - t.event_fraction));
    leg.target = touchdownTarget(i, t, nullptr);
    leg.target.liftoff_point = start.position;
    leg.plan.plan(start, s_event, t.swing_rate, t.split, leg.target);
    leg.swinging = true;
    leg.tip = leg.plan.evaluate(t.swing_progress);
  } else if (t.touched_down) {
    // Swing to its end, then stance for the rest of the tick.
    const Eigen::Vector3d landed = leg.plan.evaluate(1.0).position;
    leg.swinging = false;
    leg.tip = stanceTip(flowStance(applied_, landed, (1.0 - t.event_fraction) * dt));
  } else if (leg.swinging) {
    // Once the touchdown curve has begun the foothold stays put: moving it
    // with little time left would take unbounded accelerations, whereas a
    // change of landing velocity over the same time is bounded by the ramp.
    const bool descending = t.signal == gait::Signal::Touchdown || leg.plan.curveCount() == 1;
    trajectory::SwingTarget target =
        touchdownTarget(i, t, descending ? &leg.target.touchdown.position : nullptr);
    target.liftoff_point = leg.target.liftoff_point;
    const double moved = (target.touchdown.position - leg.target.touchdown.position).norm() +
                         (target.touchdown.velocity - leg.target.touchdown.velocity).norm();
    const double rate_change = std::abs(t.swing_rate - leg.plan.rate());
    if (moved > 1e-12 || rate_change > 1e-12 * t.swing_rate) {
      // Replan from where the tip is now, at the speed it is moving now.
      const TipState now = leg.plan.evaluate(t.swing_progress);
      leg.target = target;
      leg.plan.plan(now, t.swing_progress, t.swing_rate, t.split, target);
    }
    leg.tip = leg.plan.evaluate(t.swing_progress);
  } else {
    leg.tip = stanceTip(flowStance(applied_, leg.tip.position, dt));
  }
}

void LocomotionEngine::tick(double dt, LocomotionOutput& out) {
  const int gait_index = gaits_.indexOf(gait_);
  limit_ = limitTwist(requested_, gait_index, frequency_);
  const Twist before = applied_;
  if (dt > 0.0) rampTwist(limit_.limited, dt);
  const Twist rate = dt > 0.0 ? Twist{(applied_.vx - before.vx) / dt, (applied_.vy - before.vy) / dt,
                                      (applied_.wz - before.wz) / dt}
                              : Twist{};

  if (standing_ && !limit_.limited.isZero()) {
    generator_.start(*gait_, frequency_);
    generator_.setFrequency(frequency_, params_.frequency_rate);
    standing_ = false;
  }

  if (!standing_) {
    const bool stopping = limit_.limited.isZero() && applied_.isZero();
    bool all_home = true;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto& leg = legs_[static_cast<std::size_t>(i)];
      const bool home = !leg.swinging &&
                        (leg.tip.position - nominal_[static_cast<std::size_t>(i)]).norm() < 1e-6;
      generator_.setHold(i, stopping && home);
      all_home = all_home && home;
    }
    if (stopping && all_home) {
      standing_ = true;
    } else {
      generator_.advance(dt);
      for (int i = 0; i < model::kNumLegs; ++i) updateLeg(i, dt, rate);
    }
  }
  if (standing_) {
    for (auto& leg : legs_) {
      leg.tip.velocity.setZero();
      leg.tip.acceleration.setZero();
    }
  }

  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = legs_[static_cast<std::size_t>(i)];
    auto& o = out.legs[static_cast<std::size_t>(i)];
    o.tip = leg.tip;
    if (standing_) {
      o.signal = gait::Signal::Stance;
      o.progress = 0.0;
      o.swing_progress = 0.0;
    } else {
      const auto& t = generator_.leg(i);
      o.signal = t.signal;
      o.progress = t.progress;
      o.swing_progress = t.swing_progress;
    }
  }
  out.applied = applied_;
  out.limit = limit_;
  out.frequency = standing_ ? 0.0 : generator_.frequency();
  out.standing = standing_;
}

}  // namespace leggo::locomotion
