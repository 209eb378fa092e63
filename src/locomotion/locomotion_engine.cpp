#include "leggo/locomotion/locomotion_engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "leggo/locomotion/stumble.hpp"
#include "leggo/locomotion/swing_adaptation.hpp"
#include "leggo/locomotion/walk_plane.hpp"
#include "leggo/trajectory/stance_motion.hpp"
#include "leggo/model/math.hpp"

namespace leggo::locomotion {
namespace {

using trajectory::flowStance;
using trajectory::scaled;
using trajectory::stanceAcceleration;
using trajectory::stanceVelocity;

bool equal(const Twist& a, const Twist& b) { return a.vx == b.vx && a.vy == b.vy && a.wz == b.wz; }

Eigen::Vector2d linearPart(const Twist& t) { return {t.vx, t.vy}; }
Eigen::Matrix<double, 1, 1> angularPart(const Twist& t) { return Eigen::Matrix<double, 1, 1>(t.wz); }

Twist combine(const Eigen::Vector2d& linear, const Eigen::Matrix<double, 1, 1>& angular) {
  return {linear.x(), linear.y(), angular(0)};
}

/// Scale on the command while the first stances, begun at the nominal
/// footholds, are still being walked (1 once they all have lifted off).
double startupScale(const LocomotionData& d) { return d.startup_remaining > 0.0 ? d.startup_scale : 1.0; }

/// The applied twist and its rate `horizon` seconds ahead if the limited
/// command stays as it is: the ramp is deterministic, and so is the end of
/// the startup scale (then the ramp heads for the full command).
void predictTwist(const LocomotionData& d, double horizon, Twist& twist, Twist& rate) {
  Eigen::Vector2d v, a;
  Eigen::Matrix<double, 1, 1> w, wd;
  if (startupScale(d) >= 1.0 || horizon <= d.startup_remaining) {
    d.linear.predict(horizon, v, a);
    d.angular.predict(horizon, w, wd);
  } else {
    const double after = horizon - d.startup_remaining;
    d.linear.replanned(d.startup_remaining, linearPart(d.limit.limited)).predict(after, v, a);
    d.angular.replanned(d.startup_remaining, angularPart(d.limit.limited)).predict(after, w, wd);
  }
  twist = combine(v, w);
  rate = combine(a, wd);
}

/// The largest scale k of the limited command whose start keeps every leg
/// that began in stance at its nominal foothold within half a stance of it
/// until it lifts off.
double computeStartupScale(const LocomotionModel& m, const LocomotionData& d) {
  const Twist& full = d.limit.limited;
  if (d.startup_remaining <= 0.0 || full.isZero()) return 1.0;
  double tip_speed = 0.0;  // the fastest stance foot at the full command
  for (int i = 0; i < model::kNumLegs; ++i) {
    const Eigen::Vector3d u = stanceVelocity(full, m.nominalFoothold(i));
    tip_speed = std::max(tip_speed, std::hypot(u.x(), u.y()));
  }
  const double r = d.startup_remaining;
  const double allowed = 0.5 * d.startup_stance_time * tip_speed;
  const double linear = std::hypot(full.vx, full.vy), angular = std::abs(full.wz);
  // Distance walked by r, as a share of the full command's speed: the
  // channel that gets there sooner (more travel) counts.
  auto travel = [&](double k) {
    double share = 0.0;
    if (linear > 0.0) share = std::max(share, d.linear.curve(k * linear).integral(r) / linear);
    if (angular > 0.0) share = std::max(share, d.angular.curve(k * angular).integral(r) / angular);
    return tip_speed * share;
  };
  if (travel(1.0) <= allowed) return 1.0;
  // A fixed-length bisection on a closed form (no IK): 2⁻³⁰ of the command.
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (travel(mid) <= allowed ? lo : hi) = mid;
  }
  return lo;
}

/// A leg's ground relative to the slope the body poses to: its last ground
/// height less the posed plane's height at its foothold (both along the
/// vertical), within reach_depth of it. Without posing, the ground height
/// itself within reach_depth.
double offPlane(const LocomotionModel& m, const LocomotionData& d, int leg) {
  const auto k = static_cast<std::size_t>(leg);
  const double reach = m.params().terrain.reach_depth;
  return std::clamp(d.legs[k].ground - d.plane_height[k], -reach, reach);
}

/// The legs' off-plane heights' mean, m: the body's own height error, which
/// every posture height leaves out.
double offPlaneMean(const LocomotionModel& m, const LocomotionData& d) {
  double sum = 0.0;
  for (int i = 0; i < model::kNumLegs; ++i) sum += offPlane(m, d, i);
  return sum / static_cast<double>(model::kNumLegs);
}

/// Where a leg's foot stands for the ground it last found: its nominal
/// foothold's height plus that ground's height relative to the others'
/// (and to the slope the body poses to). On a rock the
/// feet keep the relative heights the ground has and the body its height
/// above their mean; on a slope the body posed to it has the slope's part
/// in its own tilt. Relative heights only, as a ground height found relative
/// to the body also holds the body's own height error, which would otherwise
/// feed back (the body sinks, the next foot is found higher, the body sinks
/// further).
double postureHeight(const LocomotionModel& m, const LocomotionData& d, int leg) {
  return m.nominalFoothold(leg).z() + offPlane(m, d, leg) - offPlaneMean(m, d);
}

/// The same for a foothold on the ground the map shows there (perception).
double perceivedHeight(const LocomotionModel& m, const LocomotionData& d, int leg) {
  const auto k = static_cast<std::size_t>(leg);
  const double reach = m.params().terrain.reach_depth;
  const double off = std::clamp(d.legs[k].perceived_ground - d.plane_height[k], -reach, reach);
  return m.nominalFoothold(leg).z() + off - offPlaneMean(m, d);
}

/// The grounds the feet last found over their nominal footholds: level
/// frame (the nominal footholds turned by the estimated vertical), heights
/// along the vertical.
std::array<Eigen::Vector3d, model::kNumLegs> groundPoints(const LocomotionModel& m, const LocomotionData& d) {
  const Eigen::Matrix3d level = levelFromBody(d.up);
  std::array<Eigen::Vector3d, model::kNumLegs> points;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    points[k] = level * m.nominalFoothold(i);
    points[k].z() = d.legs[k].ground;
  }
  return points;
}

/// The walk plane through the grounds the feet last found, the part of its
/// slope the body poses to (first-order filtered) and that part's height at
/// each nominal foothold. Level frame: the nominal footholds turned by the
/// estimated vertical; heights along it. `plane`: the fit through them
/// (null when they span none: the posed slope holds). Nothing to do without
/// posing (the gradient and heights stay zero: a level body).
void updateWalkPlane(const LocomotionModel& m, LocomotionData& d,
                     const std::array<Eigen::Vector3d, model::kNumLegs>& points, const WalkPlane* plane, double dt) {
  const TerrainParams& p = m.params().terrain;
  if (p.walk_plane_share <= 0.0) return;
  if (dt > 0.0 && plane != nullptr) {
    const Eigen::Vector2d target = posedGradient(plane->gradient, p.walk_plane_share, p.walk_plane_max_tilt);
    d.posed_gradient += model::lowPassGainOfTimeConstant(p.walk_plane_time, dt) * (target - d.posed_gradient);
  }
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    d.plane_height[k] = d.posed_gradient.dot(points[k].head<2>());
  }
}

/// Where and how a swing should land: the foothold run back through half a
/// stance of the twist expected at touchdown. `frozen_position`, if given,
/// keeps the foothold and only updates the landing velocity.
trajectory::SwingTarget touchdownTarget(const LocomotionModel& m, const LocomotionData& d, int leg,
                                        const gait::LegTiming& timing, const Eigen::Vector3d* frozen_position) {
  // Land where the coming stance passes the nominal foothold at its midpoint
  // (for a straight walk, the nominal foothold plus half the stride), with
  // the velocity and acceleration of the twist the ramp will have reached at
  // touchdown, so that a constant command needs no replanning. For a twist
  // still ramping, the first half of the stance travels (to second order)
  // what the twist a quarter into the stance would, so no stance of a
  // speed-up walks further than the steady state at the final speed.
  const double time_left =
      timing.swing_rate > 0.0 ? (1.0 - timing.swing_progress) / timing.swing_rate : 0.0;
  Twist twist, rate, quarter, unused;
  predictTwist(d, time_left, twist, rate);
  predictTwist(d, time_left + 0.25 * timing.stance_duration, quarter, unused);
  trajectory::SwingTarget target;
  const Eigen::Vector3d& nominal = m.nominalFoothold(leg);
  const LegData& this_leg = d.legs[static_cast<std::size_t>(leg)];
  target.touchdown.position = frozen_position != nullptr
                                  ? *frozen_position
                                  : flowStance(quarter, nominal, -0.5 * timing.stance_duration);
  // Off an edge the elevation map shows there (perception; zero otherwise).
  if (m.params().adapt_terrain && frozen_position == nullptr)
    target.touchdown.position.head<2>() += this_leg.perceived_shift;
  target.touchdown.velocity = stanceVelocity(twist, target.touchdown.position);
  target.touchdown.acceleration =
      stanceAcceleration(twist, rate, target.touchdown.position, target.touchdown.velocity);
  // Where this leg last found the ground, if it adapts to terrain (a frozen
  // foothold has it already).
  if (m.params().adapt_terrain && frozen_position == nullptr)
    target.touchdown.position.z() = this_leg.perceived ? perceivedHeight(m, d, leg) : postureHeight(m, d, leg);
  // And still moving down as it gets there (body frame: on a posed slope,
  // along the walk plane's normal), so that ground a little higher than
  // planned is met at the swing's end, not on its slow approach.
  if (m.params().adapt_terrain) target.touchdown.velocity.z() -= m.params().terrain.touchdown_speed;
  target.swing_height = m.params().adapt_terrain
                            ? adaptedApex(m.params().swing_height, m.params().terrain,
                                          this_leg.perceived ? std::max(d.step_found, this_leg.perceived_rise)
                                                             : d.step_found,
                                          this_leg.raise)
                            : m.params().swing_height;
  return target;
}

/// The ramp's twist and rate at `fraction` of a tick of `dt` s: from the
/// tick's start at constant jerk (the change of rate over the tick), which
/// is exact within one of the ramp's constant-jerk phases.
void twistWithinTick(const LocomotionData& d, double fraction, double dt, Twist& twist, Twist& rate) {
  const double tau = fraction * dt;
  auto at = [&](double v0, double r0, double r1, double& v, double& r) {
    const double jerk = dt > 0.0 ? (r1 - r0) / dt : 0.0;
    v = v0 + r0 * tau + 0.5 * jerk * tau * tau;
    r = r0 + jerk * tau;
  };
  at(d.previous.vx, d.previous_rate.vx, d.applied_rate.vx, twist.vx, rate.vx);
  at(d.previous.vy, d.previous_rate.vy, d.applied_rate.vy, twist.vy, rate.vy);
  at(d.previous.wz, d.previous_rate.wz, d.applied_rate.wz, twist.wz, rate.wz);
}

/// A stance foot at p: moving with the ground under the applied twist.
TipState stanceTip(const LocomotionData& d, const Eigen::Vector3d& p) {
  TipState s;
  s.position = p;
  s.velocity = stanceVelocity(d.applied, p);
  s.acceleration = stanceAcceleration(d.applied, d.applied_rate, p, s.velocity);
  return s;
}

/// The stance flowed on by one tick.
TipState stanceStep(const LocomotionData& d, const LegData& leg, double dt) {
  return stanceTip(d, flowStance(d.applied, leg.tip.position, dt));
}

/// The ground where the foot now is (measured): the next foothold's height,
/// along the vertical (the nominal foothold's z is its height below a level
/// body). Not clamped here: on a slope the body poses to, a foot's ground can
/// be further than reach_depth from the body's level and still be on the
/// plane (the plane's fit needs it as found); offPlane() bounds what the foot
/// is asked to reach.
void recordGround(const LocomotionModel& m, const LocomotionData& d, LegData& leg, int i) {
  const double h = d.measured_tip[static_cast<std::size_t>(i)].dot(d.up);
  leg.ground = h - m.nominalFoothold(i).z();
}

/// A standing foot moves to its posture height at posture_speed (the body
/// rises or sinks over it).
TipState posed(const LocomotionModel& m, const LocomotionData& d, int i, TipState s, double dt) {
  if (!m.params().adapt_terrain) return s;
  const double step = m.params().terrain.posture_speed * dt;
  const double dz = std::clamp(postureHeight(m, d, i) - s.position.z(), -step, step);
  s.position.z() += dz;
  s.velocity.z() = dt > 0.0 ? dz / dt : 0.0;
  return s;
}

/// Stance up to the instant of liftoff, then a swing planned from there,
/// starting with the stance's velocity and acceleration at that instant:
/// while the twist ramps, those of the twist then, not at the tick's end
/// (which gave the swing a velocity step of one tick's ramp).
void liftOff(const LocomotionModel& m, const LocomotionData& d, LegData& leg, int i, const gait::LegTiming& t,
             double dt) {
  leg.early = false;
  leg.landing = false;
  leg.reaching = false;
  leg.raise = 0.0;
  leg.retry_from = 0.0;
  leg.blocked_time = 0.0;
  TipState start;
  start.position = flowStance(d.applied, leg.tip.position, t.event_fraction * dt);
  Twist twist, rate;
  twistWithinTick(d, t.event_fraction, dt, twist, rate);
  start.velocity = stanceVelocity(twist, start.position);
  start.acceleration = stanceAcceleration(twist, rate, start.position, start.velocity);
  const double s_event = std::max(0.0, t.swing_progress - t.swing_rate * dt * (1.0 - t.event_fraction));
  leg.target = touchdownTarget(m, d, i, t, nullptr);
  leg.planned_shift = leg.perceived_shift;
  leg.target.liftoff_point = start.position;
  leg.plan.plan(start, s_event, t.swing_rate, t.split, leg.target);
  leg.swinging = true;
  leg.tip = leg.plan.evaluate(t.swing_progress);
}

/// Down at reach_speed, moving with the stance feet, to reach_depth below the planned foothold.
void reachDown(const TerrainParams& terrain, const LocomotionData& d, LegData& leg, double dt) {
  TipState s = stanceStep(d, leg, dt);
  const double floor = leg.target.touchdown.position.z() - terrain.reach_depth;
  if (s.position.z() > floor) {
    s.position.z() = std::max(floor, s.position.z() - terrain.reach_speed * dt);
    s.velocity.z() = -terrain.reach_speed;
  }
  leg.tip = s;
}

/// The progress and rate the leg's plan runs on: the gait's, or after a
/// stumble the rest of the swing mapped onto a swing of its own.
double planProgress(const LegData& leg, const gait::LegTiming& t) {
  if (leg.retry_from <= 0.0) return t.swing_progress;
  return std::clamp((t.swing_progress - leg.retry_from) / (1.0 - leg.retry_from), 0.0, 1.0);
}
double planRate(const LegData& leg, const gait::LegTiming& t) {
  return leg.retry_from > 0.0 ? t.swing_rate / (1.0 - leg.retry_from) : t.swing_rate;
}

/// A swing under way whose target may have moved. Once the touchdown curve
/// has begun the foothold stays put: moving it with little time left would
/// take unbounded accelerations, whereas the change of landing velocity over
/// the same time is bounded by the ramp's jerk.
void followSwing(const LocomotionModel& m, const LocomotionData& d, LegData& leg, int i, const gait::LegTiming& t) {
  const bool descending = t.signal == gait::Signal::Touchdown || leg.plan.descending();
  trajectory::SwingTarget target = touchdownTarget(m, d, i, t, descending ? &leg.target.touchdown.position : nullptr);
  target.liftoff_point = leg.target.liftoff_point;
  const double moved = (target.touchdown.position - leg.target.touchdown.position).norm() +
                       (target.touchdown.velocity - leg.target.touchdown.velocity).norm() +
                       (target.touchdown.acceleration - leg.target.touchdown.acceleration).norm() +
                       (leg.perceived_changed ? std::abs(target.swing_height - leg.target.swing_height) : 0.0);
  leg.perceived_changed = false;
  const double s = planProgress(leg, t), rate = planRate(leg, t);
  const double rate_change = std::abs(rate - leg.plan.rate());
  if (moved > 1e-12 || rate_change > 1e-9 * rate) {
    // Replan from the tip's current position, velocity and acceleration.
    const TipState now = leg.plan.evaluate(s);
    leg.target = target;
    if (!descending) leg.planned_shift = leg.perceived_shift;
    leg.plan.plan(now, s, rate, t.split, target);
  }
  leg.tip = leg.plan.evaluate(s);
}

/// Whether a swing's foot, on its way up or across (not yet descending), has
/// just been found blocked: held back behind its command for stumble_dwell.
/// One stumble per swing: a retried swing (retry_from > 0) is not watched.
bool findStumble(const LocomotionModel& m, const LocomotionData& d, LegData& leg, int i, const gait::LegTiming& t,
                 double dt) {
  const TerrainParams& terrain = m.params().terrain;
  // One retry per swing: a retried swing moves faster than the gait's (the
  // rest of the swing's time for a whole swing), so it trails its command
  // further and would be taken for blocked again.
  const bool rising = m.params().adapt_terrain && leg.swinging && !leg.plan.descending() && leg.retry_from <= 0.0 &&
                      (t.signal == gait::Signal::Liftoff || t.signal == gait::Signal::Midswing);
  const double lag = rising ? lagAlongSwing(leg.tip.position, d.measured_tip[static_cast<std::size_t>(i)],
                                             leg.target.liftoff_point, leg.target.touchdown.position)
                            : 0.0;
  leg.blocked_time = blockedTime(leg.blocked_time, lag, terrain.stumble_lag, dt);
  return rising && terrain.stumble_raise > 0.0 && leg.blocked_time >= terrain.stumble_dwell;
}

/// The reflex: the rest of the swing replanned as a swing of its own (up,
/// across and down in the gait's shares) from where the foot is — the
/// commanded tip steps back to the measured one, keeping its planned
/// velocity and acceleration — over an apex raised by stumble_raise, from
/// the height the swing left the ground at. The height the foot was stopped
/// at is a step found.
void raiseBlockedSwing(const LocomotionModel& m, LocomotionData& d, LegData& leg, int i, const gait::LegTiming& t) {
  const TerrainParams& terrain = m.params().terrain;
  const auto k = static_cast<std::size_t>(i);
  ++leg.stumbles;
  leg.stumbled = true;
  const double stopped_at = (d.measured_tip[k] - leg.target.touchdown.position).dot(d.up);
  d.step_found = rememberStep(d.step_found, stopped_at, terrain.step_memory, 0.0);
  leg.raise += terrain.stumble_raise;
  TipState now = leg.plan.evaluate(planProgress(leg, t));
  now.position = d.measured_tip[k];
  const double liftoff_height = leg.target.liftoff_point.z();
  leg.target = touchdownTarget(m, d, i, t, nullptr);
  leg.planned_shift = leg.perceived_shift;
  leg.target.liftoff_point = Eigen::Vector3d(now.position.x(), now.position.y(), liftoff_height);
  leg.retry_from = t.swing_progress;
  // Velocity and acceleration per unit of the mapped progress are the same
  // per second: the plan's rate carries the mapping.
  leg.plan.plan(now, 0.0, planRate(leg, t), t.split, leg.target);
  leg.tip = leg.plan.evaluate(0.0);
}

void updateLeg(const LocomotionModel& m, LocomotionData& d, int i, double dt) {
  LegData& leg = d.legs[static_cast<std::size_t>(i)];
  const gait::LegTiming& t = d.generator.leg(i);
  const bool adapt = m.params().adapt_terrain;
  const TerrainParams& terrain = m.params().terrain;
  // A contact counts once it has lasted: the swing's own accelerations
  // (its touchdown curve's start) shake the force estimate past the
  // threshold for a few milliseconds.
  leg.contact_time = d.contact[static_cast<std::size_t>(i)] ? leg.contact_time + dt : 0.0;
  const bool down = adapt && leg.contact_time >= terrain.contact_dwell;
  leg.stumbled = false;
  const bool stumbled = findStumble(m, d, leg, i, t, dt);

  if (t.lifted_off) {
    liftOff(m, d, leg, i, t, dt);
  } else if (t.touched_down && leg.early) {
    // The clock catches up with a foot already down.
    leg.early = false;
    leg.tip = posed(m, d, i, stanceStep(d, leg, dt), dt);
  } else if (t.touched_down) {
    // Swing to its end, then stance for the rest of the tick (adapting to
    // terrain, landing until its contact is confirmed).
    const Eigen::Vector3d landed = leg.plan.evaluate(1.0).position;
    leg.swinging = false;
    leg.tip = stanceTip(d, flowStance(d.applied, landed, (1.0 - t.event_fraction) * dt));
    if (down) recordGround(m, d, leg, i);
    leg.landing = adapt && !down;
    leg.landing_time = 0.0;
  } else if ((leg.landing || leg.reaching) && down) {
    // The ground, where the foot now is.
    leg.landing = false;
    leg.reaching = false;
    recordGround(m, d, leg, i);
    leg.tip = posed(m, d, i, stanceStep(d, leg, dt), dt);
  } else if (leg.landing) {
    // In stance meanwhile (the contact detector takes a few milliseconds to
    // confirm what is there); reaching on down once it is late.
    leg.landing_time += dt;
    leg.reaching = leg.landing_time >= terrain.late_after;
    leg.landing = !leg.reaching;
    leg.tip = stanceStep(d, leg, dt);
  } else if (leg.reaching) {
    reachDown(terrain, d, leg, dt);
  } else if (leg.swinging && down && t.signal == gait::Signal::Touchdown) {
    // Down early, on the way down: stance from where it met the ground.
    leg.swinging = false;
    leg.early = true;
    recordGround(m, d, leg, i);
    leg.tip = posed(m, d, i, stanceStep(d, leg, dt), dt);
  } else if (stumbled) {
    raiseBlockedSwing(m, d, leg, i, t);
  } else if (leg.swinging && d.steady && !leg.perceived_changed && planRate(leg, t) == leg.plan.rate()) {
    // Walking steadily (command reached, no start-up scale, same timing): the
    // target cannot have moved since the plan was made.
    leg.tip = leg.plan.evaluate(planProgress(leg, t));
  } else if (leg.swinging) {
    followSwing(m, d, leg, i, t);
  } else {
    leg.tip = posed(m, d, i, stanceStep(d, leg, dt), dt);
  }
}

/// The step frequency to walk the latest command at: the one asked for, or
/// with adapt_frequency, when the limits cut the command there, the one
/// nearest to it among those that allow the most of it. The workspace's
/// bound grows in proportion to the frequency and the joints' falls with it
/// (the swing's lift gets faster), so the best lies where the whole command
/// first fits the workspace or where the two bounds meet. A bounded scan of
/// the frequency range, run when the request changes.
double stepTarget(const LocomotionModel& m, const LocomotionData& d) {
  if (!m.params().adapt_frequency) return d.frequency;
  const CommandLimit at_asked = m.limitTwist(d.requested, d.gait, d.frequency);
  if (at_asked.limiter == Limiter::None || at_asked.limiter == Limiter::Invalid) return d.frequency;
  const double lo = m.params().min_frequency, hi = m.params().max_frequency;
  double best_f = d.frequency, best_scale = at_asked.scale;
  auto consider = [&](double f) {
    const double scale = m.limitTwist(d.requested, d.gait, f).scale;
    const bool more = scale > best_scale * (1.0 + 1e-9) + 1e-12;
    const bool as_much_nearer = !(scale < best_scale * (1.0 - 1e-9)) && std::abs(f - d.frequency) < std::abs(best_f - d.frequency);
    if (more || as_much_nearer) {
      best_scale = std::max(best_scale, scale);
      best_f = f;
    }
  };
  // Where the workspace alone would allow the whole command, then the range.
  if (at_asked.limiter == Limiter::Workspace) consider(std::clamp(d.frequency / at_asked.boundary, lo, hi));
  constexpr int kSteps = 2 * LocomotionModel::kJointTableSize;
  for (int k = 0; k <= kSteps; ++k) consider(lo + (hi - lo) * k / kSteps);
  return best_f;
}

/// Recompute the step frequency's target and the limit when what they depend on changed.
void updateLimit(const LocomotionModel& m, LocomotionData& d) {
  const bool same_request = d.limit_valid && equal(d.requested, d.limit.requested) && d.gait == d.limit_gait &&
                            d.frequency == d.limit_base_frequency;
  if (!same_request) d.step_target = stepTarget(m, d);
  if (!d.standing) d.generator.setFrequency(d.step_target, m.params().frequency_rate);
  const double f = d.standing ? d.step_target : std::min(d.step_target, d.generator.frequency());
  if (same_request && f == d.limit.frequency) return;
  d.limit = m.limitTwist(d.requested, d.gait, f);
  d.limit.frequency = f;
  d.limit_valid = true;
  d.limit_gait = d.gait;
  d.limit_base_frequency = d.frequency;
}

void startWalking(const LocomotionModel& m, LocomotionData& d) {
  d.generator.start(m.gait(d.gait), d.step_target);
  d.generator.setFrequency(d.step_target, m.params().frequency_rate);
  d.standing = false;
  // The longest first stance, walked from the nominal foothold.
  d.startup_remaining = 0.0;
  d.startup_stance_time = d.generator.leg(0).stance_duration;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& t = d.generator.leg(i);
    if (t.signal == gait::Signal::Stance)
      d.startup_remaining = std::max(d.startup_remaining, (1.0 - t.progress) * t.stance_duration);
  }
  d.startup_scale = computeStartupScale(m, d);
}

/// Walk one tick, or come to a stand once every leg is home and the twist is zero.
void walk(const LocomotionModel& m, LocomotionData& d, double dt) {
  const bool stopping = d.limit.limited.isZero() && d.applied.isZero();
  bool all_home = true;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const LegData& leg = d.legs[static_cast<std::size_t>(i)];
    // Adapting to terrain, a foot is home over its nominal foothold at whatever height the ground is.
    const Eigen::Vector3d off = leg.tip.position - m.nominalFoothold(i);
    const double away = m.params().adapt_terrain ? off.head<2>().norm() : off.norm();
    const bool home = !leg.swinging && !leg.reaching && !leg.landing && away < 1e-6;
    d.generator.setHold(i, stopping && home);
    all_home = all_home && home;
  }
  if (stopping && all_home) {
    d.standing = true;
    for (auto& leg : d.legs) {
      leg.tip.velocity.setZero();
      leg.tip.acceleration.setZero();
    }
    return;
  }
  d.generator.advance(dt);
  for (int i = 0; i < model::kNumLegs; ++i) updateLeg(m, d, i, dt);
  d.startup_remaining = std::max(0.0, d.startup_remaining - dt);
}

void writeOutput(const LocomotionData& d, LocomotionOutput& out) {
  for (int i = 0; i < model::kNumLegs; ++i) {
    const LegData& leg = d.legs[static_cast<std::size_t>(i)];
    LegOutput& o = out.legs[static_cast<std::size_t>(i)];
    o.tip = leg.tip;
    if (d.standing) {
      o.signal = gait::Signal::Stance;
      o.progress = 0.0;
      o.swing_progress = 0.0;
    } else {
      const auto& t = d.generator.leg(i);
      o.signal = t.signal;
      o.progress = t.progress;
      o.swing_progress = t.swing_progress;
      if (leg.early) {  // in stance by contact
        o.signal = gait::Signal::Stance;
        o.progress = 0.0;
        o.swing_progress = 0.0;
      } else if (leg.reaching) {  // in stance by the clock, not yet on the ground: unloaded
        o.signal = gait::Signal::Touchdown;
        o.progress = 1.0;
        o.swing_progress = 1.0;
      }
    }
  }
  for (std::size_t i = 0; i < out.legs.size(); ++i) {
    out.legs[i].stumbled = d.legs[i].stumbled;
    out.legs[i].stumbles = d.legs[i].stumbles;
  }
  out.step_found = d.step_found;
  out.applied = d.applied;
  out.applied_rate = d.applied_rate;
  out.limit = d.limit;
  out.frequency = d.standing ? 0.0 : d.generator.frequency();
  out.standing = d.standing;
  out.posed_normal = planeNormal(d.posed_gradient);
}

}  // namespace

LocomotionData::LocomotionData(const LocomotionModel& model, std::string_view initial_gait)
    : gait(model.gaitIndex(initial_gait)),
      frequency(std::clamp(model.params().step_frequency, model.params().min_frequency, model.params().max_frequency)),
      step_target(frequency),
      linear(model.params().linear_acceleration, model.params().linear_jerk),
      angular(model.params().angular_acceleration, model.params().angular_jerk) {
  if (gait < 0) throw std::invalid_argument("unknown gait '" + std::string(initial_gait) + "'");
  for (int i = 0; i < model::kNumLegs; ++i) legs[static_cast<std::size_t>(i)].tip.position = model.nominalFoothold(i);
}

void setTwist(LocomotionData& data, const Twist& twist) { data.requested = twist; }

void setFoot(LocomotionData& data, int leg, bool contact, const Eigen::Vector3d& measured_tip) {
  if (leg < 0 || leg >= model::kNumLegs) return;
  data.contact[static_cast<std::size_t>(leg)] = contact;
  data.measured_tip[static_cast<std::size_t>(leg)] = measured_tip;
}

// How much what the map shows must change to replan a swing: about the map's
// own noise (a cell's mean of a few hits at the scan's range noise), so a
// swing is not replanned for every scan's jitter: at 5 mm it was, and the
// flat walk's cost of transport rose (development seeds;
// docs/design/climbing.md).
constexpr double kPerceivedChange = 0.02;  // m

void setPerceivedGround(LocomotionData& data, int leg, bool known, double ground, double rise) {
  if (leg < 0 || leg >= model::kNumLegs) return;
  LegData& l = data.legs[static_cast<std::size_t>(leg)];
  known = known && std::isfinite(ground) && std::isfinite(rise);
  if (known == l.perceived && (!known || (std::abs(ground - l.perceived_ground) < kPerceivedChange &&
                                          std::abs(rise - l.perceived_rise) < kPerceivedChange)))
    return;
  l.perceived = known;
  l.perceived_ground = known ? ground : 0.0;
  l.perceived_rise = known ? std::max(0.0, rise) : 0.0;
  l.perceived_changed = true;
}

void setPerceivedShift(LocomotionData& data, int leg, const Eigen::Vector2d& shift) {
  if (leg < 0 || leg >= model::kNumLegs || !shift.allFinite()) return;
  LegData& l = data.legs[static_cast<std::size_t>(leg)];
  const bool to_zero = shift.isZero() && !l.perceived_shift.isZero();
  if (!to_zero && (shift - l.perceived_shift).norm() < kPerceivedChange) return;
  l.perceived_shift = shift;
  l.perceived_changed = true;
}

void setVertical(LocomotionData& data, const Eigen::Vector3d& up) {
  if (up.allFinite() && up.norm() > 0.5) data.up = up.normalized();
}

bool setGait(const LocomotionModel& model, LocomotionData& data, int gait_index) {
  if (gait_index < 0 || gait_index >= model.gaitCount()) return false;
  data.gait = gait_index;
  if (!data.standing) data.generator.setGait(model.gait(gait_index), model.params().transition_cycles);
  return true;
}

bool setGait(const LocomotionModel& model, LocomotionData& data, std::string_view name) {
  return setGait(model, data, model.gaitIndex(name));
}

void setFrequency(const LocomotionModel& model, LocomotionData& data, double hz) {
  if (!std::isfinite(hz)) return;
  const auto& p = model.params();
  data.frequency = std::clamp(hz, p.min_frequency, p.max_frequency);
  // The next tick's updateLimit() works out the target and hands it to the gait clock.
}

void tick(const LocomotionModel& model, LocomotionData& d, double dt, LocomotionOutput& out) {
  updateLimit(model, d);
  // Steady: the touchdown targets depend on nothing that changes — the ramp
  // has reached the limited command and no start-up scale is pending.
  d.steady = d.startup_remaining <= 0.0 && d.linear.settled() && d.angular.settled() &&
             equal(combine(d.linear.goal(), d.angular.goal()), d.limit.limited) &&
             !d.generator.transitioning() && d.generator.frequency() == d.generator.targetFrequency();

  if (d.standing && !d.limit.limited.isZero()) startWalking(model, d);
  const Twist goal = scaled(d.limit.limited, startupScale(d));
  d.linear.setGoal(linearPart(goal));
  d.angular.setGoal(angularPart(goal));
  if (dt > 0.0) {
    d.linear.advance(dt);
    d.angular.advance(dt);
  }
  d.previous = d.applied;
  d.previous_rate = d.applied_rate;
  predictTwist(d, 0.0, d.applied, d.applied_rate);

  if (model.params().adapt_terrain) {
    // One fit of the grounds a tick, for the body's posing and the step found.
    const auto points = groundPoints(model, d);
    WalkPlane plane;
    const bool fitted = fitWalkPlane(points, plane);
    updateWalkPlane(model, d, points, fitted ? &plane : nullptr, dt);
    const double step = fitted ? groundSpread(points, plane) : 0.0;
    d.step_found = rememberStep(d.step_found, step, model.params().terrain.step_memory, dt);
  }
  if (!d.standing) walk(model, d, dt);
  writeOutput(d, out);
}

}  // namespace leggo::locomotion
