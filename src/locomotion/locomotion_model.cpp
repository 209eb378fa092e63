#include "leggo/locomotion/locomotion_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leggo/model/leg_kinematics.hpp"
#include "leggo/trajectory/stance_motion.hpp"
#include "leggo/trajectory/swing_plan.hpp"

namespace leggo::locomotion {
namespace {

using trajectory::flowStance;
using trajectory::scaled;
using trajectory::stanceVelocity;
using trajectory::TipState;

bool finite(const Twist& t) { return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.wz); }

// Relative tolerance of the workspace boundary searches.
constexpr double kSearchTolerance = 2e-3;
// No direction is walkable beyond this (m/s): a bound for the bracket.
constexpr double kSpeedCap = 100.0;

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

LocomotionModel::LocomotionModel(const model::RobotModel& robot, const LocomotionParams& params,
                                 const gait::GaitTable& gaits)
    : robot_(robot), params_(params), gaits_(gaits), envelope_(robot) {
  stance_height_ = params.stance_height > 0.0 ? params.stance_height : robot.stance_height;
  for (int i = 0; i < model::kNumLegs; ++i) {
    auto& n = nominal_[static_cast<std::size_t>(i)];
    n = robot.legs[static_cast<std::size_t>(i)].nominal_foothold;
    n.z() = -stance_height_ + robot.foot_radius;
    turn_radius_ = std::max(turn_radius_, std::hypot(n.x(), n.y()));
  }
  // The workspace once; the speed limit and the workspace table per gait
  // (both depend on the duty factor, the table on the swing split too).
  capability_ = model::analyseCapability(robot);
  limits_.resize(gaits.gaits.size());
  for (int g = 0; g < gaitCount(); ++g) {
    auto& limits = limits_[static_cast<std::size_t>(g)];
    // Gaits of the same duty factor and split (ripple and amble, the six
    // five-leg gaits) walk the same steps: their limits are computed once.
    bool shared = false;
    for (int e = 0; e < g && !shared; ++e) {
      const gait::GaitSpec &a = gait(e), &b = gait(g);
      if (a.duty_factor == b.duty_factor && a.split.liftoff == b.split.liftoff &&
          a.split.midswing == b.split.midswing && a.split.touchdown == b.split.touchdown) {
        limits = limits_[static_cast<std::size_t>(e)];
        shared = true;
      }
    }
    if (shared) continue;
    for (int k = 0; k < kJointTableSize; ++k) {
      const double f = jointTableFrequency(k);
      // Bisect the speed at which the step's worst joint reaches the margin
      // (none at all when the lift alone asks for more).
      auto ok = [&](double v) { return jointSpeedRatio(g, f, v) <= params_.speed_margin; };
      double lo = 0.0, hi = 2.0 * std::max(capability_.speed.top_speed, 0.1);
      if (!ok(lo)) {
        limits.joint_speed[static_cast<std::size_t>(k)] = 0.0;
        continue;
      }
      while (ok(hi) && hi < kSpeedCap) hi *= 2.0;
      while (hi - lo > kSearchTolerance * hi) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? lo : hi) = mid;
      }
      limits.joint_speed[static_cast<std::size_t>(k)] = lo;
    }
    int binding_leg = 0;
    limits.workspace = DirectionTable(kTableCells, [&](const Eigen::Vector3d& u, double hint) {
      return walkableSpeed(u, g, hint, binding_leg);
    });
  }
}

Twist LocomotionModel::twistAlong(const Eigen::Vector3d& u, double speed) const {
  return {speed * u.x(), speed * u.y(), speed * u.z() / turn_radius_};
}

bool LocomotionModel::walkable(const Twist& twist, int gait_index, double frequency) const {
  for (int i = 0; i < model::kNumLegs; ++i)
    if (!legWalkable(twist, gait_index, frequency, i)) return false;
  return true;
}

bool LocomotionModel::legWalkable(const Twist& twist, int gait_index, double frequency, int i) const {
  // The steady-state step with its stance stretched by 1/stride_margin (room
  // for transients): every point of the stance arc and of the swing that
  // returns along it must lie inside the leg's fore–aft workspace (which keeps
  // the neighbour buffer) and be reachable by exact IK inside the limits.
  const gait::GaitSpec& g = gait(gait_index);
  const double stance_time = g.duty_factor / frequency;
  const double stretch = 0.5 * stance_time / params_.stride_margin;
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
  swing.plan(liftoff, 0.0, frequency / (1.0 - g.duty_factor), g.split, target);
  constexpr int kSwingSamples = 20;
  for (int k = 1; k < kSwingSamples; ++k) {
    if (!inside(swing.evaluate(static_cast<double>(k) / kSwingSamples).position)) return false;
  }
  return true;
}

double LocomotionModel::walkableSpeed(const Eigen::Vector3d& u, int gait_index, double hint, int& binding_leg) const {
  // The walkable speed is the smallest of the legs' own. Leg by leg: a leg
  // that walks the best speed so far costs one check; one that does not has
  // its own boundary bisected below it (bracketed first around the
  // neighbouring direction's answer). Most directions are bound by one or
  // two legs, so this costs a third of bisecting all six legs together; the
  // leg that bound the neighbouring direction goes first.
  double best = kSpeedCap;
  const int first = binding_leg;
  for (int n = 0; n < model::kNumLegs; ++n) {
    const int leg = (first + n) % model::kNumLegs;
    auto ok = [&](double s) { return legWalkable(twistAlong(u, s), gait_index, kTableFrequency, leg); };
    if (ok(best)) continue;
    double lo = 0.0, hi = best;
    if (hint > 0.0 && hint < best) {
      const double above = std::min(best, 1.05 * hint), below = 0.95 * hint;
      if (ok(above)) {
        lo = above;
      } else {
        hi = above;
        (ok(below) ? lo : hi) = below;
      }
    }
    while (hi - lo > kSearchTolerance * hi) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? lo : hi) = mid;
    }
    best = lo;
    binding_leg = leg;
  }
  return best;
}

double LocomotionModel::jointTableFrequency(int k) const {
  return params_.min_frequency + (params_.max_frequency - params_.min_frequency) * k / (kJointTableSize - 1);
}

double LocomotionModel::jointSpeedLimit(int gait_index, double frequency) const {
  const auto& table = limits_[static_cast<std::size_t>(gait_index)].joint_speed;
  const double span = params_.max_frequency - params_.min_frequency;
  if (!(span > 0.0)) return table[0];
  const double x = std::clamp((frequency - params_.min_frequency) / span, 0.0, 1.0) * (kJointTableSize - 1);
  const int k = std::min(static_cast<int>(x), kJointTableSize - 2);
  const double w = x - k;
  return (1.0 - w) * table[static_cast<std::size_t>(k)] + w * table[static_cast<std::size_t>(k + 1)];
}

double LocomotionModel::jointSpeedRatio(int gait_index, double frequency, double speed) const {
  const gait::GaitSpec& g = gait(gait_index);
  const Twist twist{speed, 0.0, 0.0};
  const double half = 0.5 * g.duty_factor / frequency;  // s, half the stance
  double worst = 0.0;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = robot_.legs[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& nominal = nominal_[static_cast<std::size_t>(i)];
    // A point the leg cannot reach is the workspace limit's to refuse.
    auto rate = [&](const TipState& tip) {
      const model::IkResult ik = model::inverseKinematics(leg, tip.position);
      if (ik.status != model::IkStatus::Ok) return;
      model::JointVector qd;
      model::jointVelocities(leg, ik.q, tip.velocity, qd);
      for (int k = 0; k < model::kJointsPerLeg; ++k)
        worst = std::max(worst, std::abs(qd[k]) / envelope_.maxSpeed(i, k, ik.q[k]));
    };
    constexpr int kStanceSamples = 8, kSwingSamples = 24;
    for (int n = 0; n <= kStanceSamples; ++n)
      rate(trajectory::stanceState(twist, nominal, half * (1.0 - 2.0 * n / kStanceSamples)));
    trajectory::SwingTarget target;
    target.touchdown = trajectory::stanceState(twist, nominal, -half);
    const TipState liftoff = trajectory::stanceState(twist, nominal, half);
    target.liftoff_point = liftoff.position;
    target.swing_height = params_.swing_height;
    trajectory::SwingPlan swing;
    swing.plan(liftoff, 0.0, frequency / (1.0 - g.duty_factor), g.split, target);
    for (int n = 0; n <= kSwingSamples; ++n) rate(swing.evaluate(static_cast<double>(n) / kSwingSamples));
  }
  return worst;
}

double LocomotionModel::straightSpeedLimit(int gait_index, double frequency) const {
  return limitTwist({kSpeedCap, 0.0, 0.0}, gait_index, frequency).limited.vx;
}

LocomotionModel::TopSpeed LocomotionModel::walkableTopSpeed(int gait_index, double frequency) const {
  if (params_.adapt_frequency) return topSpeed(gait_index);
  return {straightSpeedLimit(gait_index, frequency), frequency};
}

LocomotionModel::TopSpeed LocomotionModel::topSpeed(int gait_index) const {
  TopSpeed best;
  constexpr int kSteps = 8 * kJointTableSize;
  for (int k = 0; k <= kSteps; ++k) {
    const double f = params_.min_frequency + (params_.max_frequency - params_.min_frequency) * k / kSteps;
    const double v = straightSpeedLimit(gait_index, f);
    if (v > best.speed) best = {v, f};
  }
  return best;
}

CommandLimit LocomotionModel::jointSpeedBound(const Twist& requested, int gait_index, double frequency) const {
  CommandLimit out;
  out.requested = requested;
  const double top = jointSpeedLimit(gait_index, frequency);
  double fastest = 0.0;
  for (const auto& nominal : nominal_) {
    const Eigen::Vector3d v = stanceVelocity(requested, nominal);
    fastest = std::max(fastest, std::hypot(v.x(), v.y()));
  }
  out.boundary = fastest > 0.0 ? top / fastest : std::numeric_limits<double>::infinity();
  out.binding = Limiter::JointSpeed;
  return out;
}

namespace {

CommandLimit finish(CommandLimit limit) {
  limit.scale = std::min(1.0, limit.boundary);
  limit.limiter = limit.boundary < 1.0 ? limit.binding : Limiter::None;
  limit.limited = scaled(limit.requested, limit.scale);
  return limit;
}

CommandLimit invalid(const Twist& requested) {
  CommandLimit out;
  out.requested = requested;
  out.limiter = out.binding = Limiter::Invalid;
  out.scale = out.boundary = 0.0;
  return out;  // limited stays zero: a NaN command stops the robot
}

}  // namespace

CommandLimit LocomotionModel::limitTwist(const Twist& requested, int gait_index, double frequency) const {
  if (!finite(requested)) return invalid(requested);
  CommandLimit out = jointSpeedBound(requested, gait_index, frequency);
  const Eigen::Vector3d w(requested.vx, requested.vy, requested.wz * turn_radius_);
  const double size = w.norm();
  if (size > 0.0) {
    const double speed = limits_[static_cast<std::size_t>(gait_index)].workspace.lookup(w) *
                         (frequency / kTableFrequency);
    const double boundary = speed / size;
    if (boundary < out.boundary) {
      out.boundary = boundary;
      out.binding = Limiter::Workspace;
    }
  }
  return finish(out);
}

CommandLimit LocomotionModel::searchLimit(const Twist& requested, int gait_index, double frequency) const {
  if (!finite(requested)) return invalid(requested);
  CommandLimit out = jointSpeedBound(requested, gait_index, frequency);
  if (requested.isZero()) return finish(out);
  auto ok = [&](double k) { return walkable(scaled(requested, k), gait_index, frequency); };
  double hi = out.boundary;
  if (ok(hi)) return finish(out);
  double lo = 0.0;
  while (hi - lo > kSearchTolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  out.boundary = lo;
  out.binding = Limiter::Workspace;
  return finish(out);
}

}  // namespace leggo::locomotion
