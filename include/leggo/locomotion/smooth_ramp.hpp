#pragma once
// A velocity ramp with bounded acceleration and bounded jerk: how the
// Locomotion Engine moves the applied twist towards the limited command, so
// that the stance feet's accelerations (which contain the twist's rate) are
// continuous and every commanded tip trajectory is C² through command
// changes. A linear ramp would step the acceleration at its start and end.
//
// A plan starts from the current value v0 and rate a0 (|a0| ≤ A) and is the
// sum of two closed-form parts, so it can be evaluated at any time ahead
// (the engine predicts the twist at each swing's touchdown):
//   brake: the rate a0 falls to zero along its own direction at jerk J,
//          in |a0|/J seconds, adding a0·|a0|/(2J) to the value;
//   line:  an S-curve from rest along the straight line from there to the
//          goal: jerk J up to the rate A (or less, for a short distance),
//          hold, jerk J back down to zero.
// While both run, |rate| ≤ (|a0| − J t) + J t = |a0| ≤ A, so the acceleration
// limit holds in norm; the jerk is at most 2J (J once the brake has ended).
// The plan ends exactly on the goal with zero rate. A new goal replans from
// the current value and rate, so value and rate stay continuous.
// Header-only, allocation-free: it runs in the control tick.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace leggo::locomotion {

/// Distance, rate and integral of an S-curve from rest over `distance` with
/// rate limit A and jerk limit J, at time t ≥ 0 after its start.
struct SCurve {
  double distance = 0.0;  ///< total change of the value
  double jerk = 1.0;
  double peak = 0.0;      ///< highest rate reached (≤ A)
  double t_jerk = 0.0;    ///< duration of each jerk phase, s
  double t_hold = 0.0;    ///< duration at the peak rate, s

  SCurve() = default;
  SCurve(double d, double a_max, double j_max) : distance(d), jerk(j_max) {
    if (d <= 0.0) return;
    if (d >= a_max * a_max / j_max) {
      peak = a_max;
      t_jerk = a_max / j_max;
      t_hold = d / a_max - t_jerk;
    } else {
      t_jerk = std::sqrt(d / j_max);
      peak = j_max * t_jerk;
    }
  }
  double duration() const { return 2.0 * t_jerk + t_hold; }

  /// Value change and rate at time t.
  void evaluate(double t, double& value, double& rate) const {
    if (distance <= 0.0 || t <= 0.0) {
      value = 0.0;
      rate = 0.0;
      return;
    }
    const double t1 = t_jerk, t2 = t_jerk + t_hold;
    if (t < t1) {
      value = 0.5 * jerk * t * t;
      rate = jerk * t;
    } else if (t < t2) {
      value = 0.5 * peak * t1 + peak * (t - t1);
      rate = peak;
    } else if (t < t2 + t1) {
      const double s = t - t2;
      value = 0.5 * peak * t1 + peak * t_hold + peak * s - 0.5 * jerk * s * s;
      rate = peak - jerk * s;
    } else {
      value = distance;
      rate = 0.0;
    }
  }

  /// ∫₀ᵗ value dτ (used for how far the stance feet walk during a ramp).
  double integral(double t) const {
    if (distance <= 0.0 || t <= 0.0) return 0.0;
    const double t1 = t_jerk, t2 = t_jerk + t_hold;
    const double i1 = jerk * t1 * t1 * t1 / 6.0;  // ∫ over the first jerk phase
    if (t < t1) return jerk * t * t * t / 6.0;
    const double v1 = 0.5 * peak * t1;
    if (t < t2) {
      const double s = t - t1;
      return i1 + v1 * s + 0.5 * peak * s * s;
    }
    const double i2 = i1 + v1 * t_hold + 0.5 * peak * t_hold * t_hold;
    const double v2 = v1 + peak * t_hold;
    const double s = std::min(t - t2, t1);
    const double i3 = i2 + v2 * s + 0.5 * peak * s * s - jerk * s * s * s / 6.0;
    return t < t2 + t1 ? i3 : i3 + distance * (t - t2 - t1);
  }
};

template <int N>
class SmoothRamp {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  SmoothRamp() = default;
  SmoothRamp(double acceleration, double jerk) : a_max_(acceleration), j_max_(jerk) {}

  /// Move towards `goal`; a goal equal to the current one keeps the plan.
  void setGoal(const Vec& goal) {
    if (goal == goal_) return;
    Vec v, a;
    evaluate(elapsed_, v, a);
    plan(v, a, goal);
  }
  /// Jump to `value` at rest (no ramp): for a robot that stops or resets.
  void reset(const Vec& value) { plan(value, Vec::Zero(), value); }

  void advance(double dt) { elapsed_ += dt; }

  /// Value and rate `ahead` seconds from now, if the goal stays.
  void predict(double ahead, Vec& value, Vec& rate) const { evaluate(elapsed_ + ahead, value, rate); }
  /// The plan that starts `ahead` seconds from now towards another goal.
  SmoothRamp replanned(double ahead, const Vec& goal) const {
    SmoothRamp r(a_max_, j_max_);
    Vec v, a;
    evaluate(elapsed_ + ahead, v, a);
    r.plan(v, a, goal);
    return r;
  }

  Vec value() const {
    Vec v, a;
    evaluate(elapsed_, v, a);
    return v;
  }
  Vec rate() const {
    Vec v, a;
    evaluate(elapsed_, v, a);
    return a;
  }
  const Vec& goal() const { return goal_; }
  /// The goal is reached (value equals it exactly, rate zero).
  bool settled() const { return elapsed_ >= duration_; }
  /// Seconds the current plan takes from its start, and how far into it we are.
  double duration() const { return duration_; }
  double elapsed() const { return elapsed_; }
  /// The S-curve from rest over `distance` with this ramp's limits.
  SCurve curve(double distance) const { return SCurve(distance, a_max_, j_max_); }

 private:
  void plan(const Vec& v0, const Vec& a0, const Vec& goal) {
    v0_ = v0;
    goal_ = goal;
    elapsed_ = 0.0;
    const double a_norm = a0.norm();
    // A rate above the limit (limits changed) is treated as the limit.
    a0_ = a_norm > a_max_ ? Vec(a0 * (a_max_ / a_norm)) : a0;
    t_brake_ = a0_.norm() / j_max_;
    const Vec start = v0_ + 0.5 * t_brake_ * a0_;
    const Vec to_goal = goal - start;
    const double d = to_goal.norm();
    direction_ = d > 0.0 ? Vec(to_goal / d) : Vec::Zero();
    line_ = SCurve(d, a_max_, j_max_);
    duration_ = std::max(t_brake_, line_.duration());
  }

  void evaluate(double t, Vec& v, Vec& a) const {
    if (t >= duration_) {
      v = goal_;
      a.setZero();
      return;
    }
    const double tb = std::min(t, t_brake_);
    const double brake_share = t_brake_ > 0.0 ? 1.0 - tb / t_brake_ : 0.0;
    const Vec brake_value = a0_ * (tb - (t_brake_ > 0.0 ? 0.5 * tb * tb / t_brake_ : 0.0));
    double s = 0.0, s_rate = 0.0;
    line_.evaluate(t, s, s_rate);
    v = v0_ + brake_value + direction_ * s;
    a = a0_ * brake_share + direction_ * s_rate;
  }

  double a_max_ = 1.0, j_max_ = 1.0;
  Vec v0_ = Vec::Zero(), a0_ = Vec::Zero(), goal_ = Vec::Zero(), direction_ = Vec::Zero();
  double t_brake_ = 0.0, duration_ = 0.0, elapsed_ = 0.0;
  SCurve line_;
};

}  // namespace leggo::locomotion
