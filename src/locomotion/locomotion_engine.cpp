#include "leggo/locomotion/locomotion_engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "leggo/model/leg_kinematics.hpp"
#include "leggo/trajectory/stance_motion.hpp"

namespace leggo::locomotion {
namespace {

using trajectory::flowStance;
using trajectory::stanceAcceleration;
using trajectory::stanceVelocity;

bool finite(const Twist& t) { return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.wz); }

Twist scaled(const Twist& t, double k) { return {t.vx * k, t.vy * k, t.wz * k}; }

// Whether a = ratio × b for some ratio > 0 (to rounding).
bool sameDirection(const Twist& a, const Twist& b, double& ratio) {
  const Eigen::Vector3d va(a.vx, a.vy, a.wz), vb(b.vx, b.vy, b.wz);
  const double nb = vb.norm();
  if (nb == 0.0 || va.norm() == 0.0) return false;
  ratio = va.dot(vb) / (nb * nb);
  return ratio > 0.0 && (va - ratio * vb).norm() <= 1e-12 * va.norm();
}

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
  // The workspace once; the speed limit per gait (it depends on the duty factor).
  capability_ = model::analyseCapability(robot);
  for (const auto& g : gaits.gaits) {
    model::CapabilityOptions options;
    options.duty_factor = g.duty_factor;
    joint_speed_limit_.push_back(model::speedLimit(robot, capability_.workspace, options).top_speed);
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

bool LocomotionEngine::walkable(const Twist& twist, const gait::GaitSpec& gait, double frequency) const {
  // The steady-state step with its stance stretched by 1/stride_margin (room
  // for transients): every point of the stance arc and of the swing that
  // returns along it must lie inside the leg's fore–aft workspace (which keeps
  // the neighbour buffer) and be reachable by exact IK inside the limits.
  const double stance_time = gait.duty_factor / frequency;
  const double stretch = 0.5 * stance_time / params_.stride_margin;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = robot_.legs[static_cast<std::size_t>(i)];
    const auto& ws = capability_.workspace[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& nominal = nominal_[static_cast<std::size_t>(i)];
    auto inside = [&](const Eigen::Vector3d& p) {
      return p.x() >= ws.x_min - 1e-9 && p.x() <= ws.x_max + 1e-9 && model::reachable(leg, p);
    };
    for (double k : {1.0, -1.0, 0.5, -0.5}) {  // the ends first: they fail first
      if (!inside(flowStance(twist, nominal, k * stretch))) return false;
    }
    const TipState liftoff = trajectory::stanceState(twist, nominal, stretch);
    trajectory::SwingTarget target;
    target.touchdown = trajectory::stanceState(twist, nominal, -stretch);
    target.liftoff_point = liftoff.position;
    target.swing_height = params_.swing_height;
    trajectory::SwingPlan swing;
    swing.plan(liftoff, 0.0, frequency / (1.0 - gait.duty_factor), gait.split, target);
    constexpr int kSwingSamples = 20;
    for (int k = 1; k < kSwingSamples; ++k) {
      if (!inside(swing.evaluate(static_cast<double>(k) / kSwingSamples).position)) return false;
    }
  }
  return true;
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
  const auto& gait = gaits_.gaits[static_cast<std::size_t>(gait_index)];

  // Joint speeds: the stance tip speed at every nominal foothold.
  const double top = params_.speed_margin * jointSpeedLimit(gait_index);
  double fastest = 0.0;
  for (const auto& nominal : nominal_) {
    const Eigen::Vector3d u = stanceVelocity(requested, nominal);
    fastest = std::max(fastest, std::hypot(u.x(), u.y()));
  }
  // The boundary is searched along the ray of the request, so that a later
  // command of another size in the same direction needs no new search. A
  // walkable request only records that its own size is allowed (boundary 1,
  // binding none) rather than paying for a search beyond it.
  double boundary = fastest > top ? top / fastest : 1.0;
  out.binding = fastest > top ? Limiter::JointSpeed : Limiter::None;
  // Workspace: the largest scale (bisection) at which every leg can walk it.
  if (!walkable(scaled(requested, boundary), gait, frequency)) {
    double lo = 0.0, hi = boundary;
    for (int it = 0; it < 16 && hi - lo > 2e-3 * hi; ++it) {  // to 0.2 %
      const double mid = 0.5 * (lo + hi);
      (walkable(scaled(requested, mid), gait, frequency) ? lo : hi) = mid;
    }
    boundary = lo;
    out.binding = Limiter::Workspace;
  }
  out.boundary = boundary;
  return applyBoundary(out, 1.0);
}

CommandLimit LocomotionEngine::applyBoundary(CommandLimit limit, double ratio) {
  // `limit.boundary` is in units of the request it was found for; the new
  // request is `ratio` times that one.
  limit.boundary /= ratio;
  limit.scale = std::min(1.0, limit.boundary);
  limit.limiter = limit.boundary < 1.0 ? limit.binding : Limiter::None;
  if (limit.binding == Limiter::None) limit.scale = 1.0;  // only called with ratio ≤ 1
  limit.limited = scaled(limit.requested, limit.scale);
  return limit;
}

double LocomotionEngine::computeStartupScale() const {
  // A leg that stands at its nominal foothold while its schedule says it is
  // early in stance would, at the full command, walk more than half a stride
  // back before its first liftoff. Slow the start until it has lifted off:
  // the largest scale k whose ramp keeps that travel within half a stance.
  if (startup_remaining_ <= 0.0 || limit_.limited.isZero()) return 1.0;
  // Computed once, when walking starts: the travel is counted from there.
  double tip_speed = 0.0;
  for (const auto& nominal : nominal_) {
    const Eigen::Vector3d u = stanceVelocity(limit_.limited, nominal);
    tip_speed = std::max(tip_speed, std::hypot(u.x(), u.y()));
  }
  const double ramp = std::max(std::hypot(limit_.limited.vx, limit_.limited.vy) / params_.linear_acceleration,
                               std::abs(limit_.limited.wz) / params_.angular_acceleration);
  const double r = startup_remaining_;
  const double allowed = 0.5 * startup_stance_time_ * tip_speed;
  auto travel = [&](double k) {
    const double t_ramp = k * ramp;  // time to reach k × the command
    return r >= t_ramp ? k * tip_speed * (r - 0.5 * t_ramp) : tip_speed * r * r / (2.0 * ramp);
  };
  if (travel(1.0) <= allowed) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (travel(mid) <= allowed ? lo : hi) = mid;
  }
  return lo;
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
  // The ramp towards the (startup-scaled) command until the startup scale
  // lifts, then towards the full command.
  auto ramp = [&](const Twist& from, const Twist& goal, double t, Twist& out, Twist& out_rate) {
    out = goal;
    out_rate = Twist{};
    const double dvx = goal.vx - from.vx, dvy = goal.vy - from.vy;
    const double dv = std::hypot(dvx, dvy);
    const double reach_v = params_.linear_acceleration * t;
    if (dv > reach_v) {
      out.vx = from.vx + dvx * (reach_v / dv);
      out.vy = from.vy + dvy * (reach_v / dv);
      out_rate.vx = dvx / dv * params_.linear_acceleration;
      out_rate.vy = dvy / dv * params_.linear_acceleration;
    }
    const double dw = goal.wz - from.wz;
    const double reach_w = params_.angular_acceleration * t;
    if (std::abs(dw) > reach_w) {
      out.wz = from.wz + std::copysign(reach_w, dw);
      out_rate.wz = std::copysign(params_.angular_acceleration, dw);
    }
  };
  const double scale = startupScale();
  if (scale >= 1.0 || horizon <= startup_remaining_) {
    ramp(applied_, scaled(limit_.limited, scale), horizon, twist, rate);
    return;
  }
  Twist at_release, unused;
  ramp(applied_, scaled(limit_.limited, scale), startup_remaining_, at_release, unused);
  ramp(at_release, limit_.limited, horizon - startup_remaining_, twist, rate);
}

trajectory::SwingTarget LocomotionEngine::touchdownTarget(int leg, const gait::LegTiming& timing,
                                                          const Eigen::Vector3d* frozen_position) const {
  // Land where the coming stance passes the nominal foothold at its midpoint:
  // the nominal foothold run back through half a stance (for a straight walk,
  // the nominal foothold plus half the stride), and with the velocity of the
  // twist the ramp will have reached at touchdown, so that a constant command
  // needs no replanning.
  const double time_left =
      timing.swing_rate > 0.0 ? (1.0 - timing.swing_progress) / timing.swing_rate : 0.0;
  // The foothold centres the coming stance on the nominal foothold: for a
  // twist still ramping, the first half of the stance travels (to second
  // order) what the twist a quarter into the stance would, so no stance of a
  // speed-up walks further than the steady state at the final speed.
  Twist twist, rate, quarter, unused;
  predictTwist(time_left, twist, rate);
  predictTwist(time_left + 0.25 * timing.stance_duration, quarter, unused);
  trajectory::SwingTarget target;
  const Eigen::Vector3d& nominal = nominal_[static_cast<std::size_t>(leg)];
  target.touchdown.position = frozen_position != nullptr
                                  ? *frozen_position
                                  : flowStance(quarter, nominal, -0.5 * timing.stance_duration);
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
  } else if (leg.swinging && steady_ && t.swing_rate == leg.plan.rate()) {
    // Walking steadily (command reached, no start-up scale, same timing): the
    // target cannot have moved since the plan was made.
    leg.tip = leg.plan.evaluate(t.swing_progress);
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
    if (moved > 1e-12 || rate_change > 1e-9 * t.swing_rate) {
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
  // Steady means the touchdown targets depend on nothing that changes: the
  // ramp has reached the limited command and no start-up scale is pending.
  const Twist& goal = limit_.limited;
  steady_ = startup_remaining_ <= 0.0 && applied_.vx == goal.vx && applied_.vy == goal.vy &&
            applied_.wz == goal.wz && !generator_.transitioning() &&
            generator_.frequency() == generator_.targetFrequency();
  // The limit is recomputed only when what it depends on changes: it runs
  // IK over every leg's stance, which is too costly for every tick.
  const int gait_index = gaits_.indexOf(gait_);
  const double f = standing_ ? frequency_ : std::min(frequency_, generator_.frequency());
  const bool same = requested_.vx == limit_.requested.vx && requested_.vy == limit_.requested.vy &&
                    requested_.wz == limit_.requested.wz;
  if (!limit_valid_ || !same || gait_index != limit_gait_ || f != limit_frequency_) {
    double ratio = 0.0;
    if (limit_valid_ && gait_index == limit_gait_ && f == limit_frequency_ &&
        limit_.limiter != Limiter::Invalid && sameDirection(requested_, limit_.requested, ratio) &&
        (limit_.binding != Limiter::None || ratio <= 1.0)) {
      // Only the size of the command changed: the boundary found along this
      // ray still holds, no IK needed.
      CommandLimit next = limit_;
      next.requested = requested_;
      limit_ = applyBoundary(next, ratio);
    } else {
      limit_ = limitTwist(requested_, gait_index, f);
    }
    limit_valid_ = true;
    limit_gait_ = gait_index;
    limit_frequency_ = f;
  }
  const Twist before = applied_;
  if (dt > 0.0) rampTwist(scaled(limit_.limited, startupScale()), dt);
  const Twist rate = dt > 0.0 ? Twist{(applied_.vx - before.vx) / dt, (applied_.vy - before.vy) / dt,
                                      (applied_.wz - before.wz) / dt}
                              : Twist{};

  if (standing_ && !limit_.limited.isZero()) {
    generator_.start(*gait_, frequency_);
    generator_.setFrequency(frequency_, params_.frequency_rate);
    standing_ = false;
    // The longest first stance, walked from the nominal foothold.
    startup_remaining_ = 0.0;
    startup_stance_time_ = generator_.leg(0).stance_duration;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto& t = generator_.leg(i);
      if (t.signal == gait::Signal::Stance)
        startup_remaining_ = std::max(startup_remaining_, (1.0 - t.progress) * t.stance_duration);
    }
    startup_scale_ = computeStartupScale();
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
      startup_remaining_ = std::max(0.0, startup_remaining_ - dt);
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
