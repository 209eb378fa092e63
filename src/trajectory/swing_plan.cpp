#include "leggo/trajectory/swing_plan.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::trajectory {
namespace {

using Vec = Eigen::Vector3d;

// Horizontal progress and height of the free points, as fractions of the
// stride and of the swing height: close to a minimum-jerk profile sampled at
// the liftoff/midswing and midswing/touchdown joins.
constexpr double kLiftAlong = 0.1;
constexpr double kLiftUp = 0.6;

// First three control points of a curve that starts in `s` and lasts t.
void startFromState(QuarticBezier& c, const TipState& s, double t) {
  c.p[0] = s.position;
  c.p[1] = s.position + s.velocity * (t / 4.0);
  c.p[2] = 2.0 * c.p[1] - c.p[0] + s.acceleration * (t * t / 12.0);
}

// Last three control points of a curve that ends in `s` after lasting t.
void endAtState(QuarticBezier& c, const TipState& s, double t) {
  c.p[4] = s.position;
  c.p[3] = s.position - s.velocity * (t / 4.0);
  c.p[2] = 2.0 * c.p[3] - c.p[4] + s.acceleration * (t * t / 12.0);
}

// Join of `first` (P0..P2 known, P4 = join point known) with `second` whose P2
// is known: P3 of first and P1 of second from C1 and C2 across the join, where
// k = T_second / T_first. Derivation: C1 gives S1 = J + k (J − F3); C2 gives
// k² (J − 2 F3 + F2) = S2 − 2 S1 + J; eliminating S1,
// F3 = (J (1 + k)² + k² F2 − S2) / (2 k (1 + k)).
void joinForward(QuarticBezier& first, QuarticBezier& second, double k) {
  const Vec& j = first.p[4];
  first.p[3] = (j * (1.0 + k) * (1.0 + k) + k * k * first.p[2] - second.p[2]) / (2.0 * k * (1.0 + k));
  second.p[0] = j;
  second.p[1] = j + k * (j - first.p[3]);
}

// The mirror image: `second` has P2..P4 known and P0 = join point; `first`
// has P2 known. m = T_first / T_second.
void joinBackward(QuarticBezier& first, QuarticBezier& second, double m) {
  const Vec& j = second.p[0];
  second.p[1] = (j * (1.0 + m) * (1.0 + m) + m * m * second.p[2] - first.p[2]) / (2.0 * m * (1.0 + m));
  first.p[4] = j;
  first.p[3] = j + m * (j - second.p[1]);
}

// Tip state at parameter w of a Bézier curve that lasts t seconds.
template <class Curve>
TipState stateOn(const Curve& c, double w, double t) {
  TipState out;
  out.position = c.position(w);
  out.velocity = c.derivative(w) / t;
  out.acceleration = c.secondDerivative(w) / (t * t);
  return out;
}

}  // namespace

void SwingPlan::plan(const TipState& start, double s0, double rate, const SwingSplit& split,
                     const SwingTarget& target) {
  target_ = target;
  rate_ = rate;
  s0 = std::clamp(s0, 0.0, 1.0 - 1e-9);

  const std::array<double, 4> full = {0.0, split.liftoff, split.liftoff + split.midswing, 1.0};
  // Which curve we are in, and whether its remnant is too short to keep.
  int k = 0;
  while (k < 2 && s0 >= full[static_cast<std::size_t>(k) + 1]) ++k;
  const double length = full[static_cast<std::size_t>(k) + 1] - full[static_cast<std::size_t>(k)];
  if (k < 2 && (full[static_cast<std::size_t>(k) + 1] - s0) < 0.25 * length) ++k;  // merge the remnant

  count_ = 3 - k;
  bounds_[0] = s0;
  for (int i = 1; i <= count_; ++i) bounds_[static_cast<std::size_t>(i)] = full[static_cast<std::size_t>(k + i)];
  auto duration = [&](int i) {
    return (bounds_[static_cast<std::size_t>(i) + 1] - bounds_[static_cast<std::size_t>(i)]) / rate_;
  };

  const Vec& p0 = target.liftoff_point;
  const Vec& p1 = target.touchdown.position;
  const double ground = std::max(p0.z(), p1.z());
  const Vec up(0.0, 0.0, 1.0);
  const Vec lift = p0 + kLiftAlong * (p1 - p0);
  const Vec approach = p1 + kLiftAlong * (p0 - p1);
  const Vec lift_point(lift.x(), lift.y(), ground + kLiftUp * target.swing_height);
  const Vec approach_point(approach.x(), approach.y(), ground + kLiftUp * target.swing_height);

  if (descending()) {
    // The touchdown remnant: one quintic from the tip's state to the
    // touchdown state (B'(0) = 5 (P1 − P0)/T, B''(0) = 20 (P2 − 2 P1 + P0)/T²).
    // Six end conditions fix it, so replanning it towards an unchanged target
    // gives back the same curve, and the quartic it replaces is one of them.
    const double t = duration(0);
    auto& q = descent_;
    q.p[0] = start.position;
    q.p[1] = q.p[0] + start.velocity * (t / 5.0);
    q.p[2] = 2.0 * q.p[1] - q.p[0] + start.acceleration * (t * t / 20.0);
    q.p[5] = p1;
    q.p[4] = q.p[5] - target.touchdown.velocity * (t / 5.0);
    q.p[3] = 2.0 * q.p[4] - q.p[5] + target.touchdown.acceleration * (t * t / 20.0);
    return;
  }

  auto& first = curves_[0];
  startFromState(first, start, duration(0));

  auto& last = curves_[static_cast<std::size_t>(count_ - 1)];
  endAtState(last, target.touchdown, duration(count_ - 1));
  last.p[0] = approach_point;

  if (count_ == 2) {
    joinBackward(first, last, duration(0) / duration(1));
    return;
  }

  // Three curves: liftoff, midswing, touchdown. The midswing middle control
  // point B2 sets the height reached at mid-swing; the tip's height there is
  // affine in B2's z, so two trial solves give the exact value.
  auto& mid = curves_[1];
  first.p[4] = lift_point;
  auto solve = [&](double b2z) {
    const Vec horizontal = 0.5 * (p0 + p1);
    mid.p[2] = Vec(horizontal.x(), horizontal.y(), b2z);
    joinForward(first, mid, duration(1) / duration(0));
    joinBackward(mid, last, duration(1) / duration(2));
    return mid.position(0.5).z();
  };
  const double apex = ground + target.swing_height;
  const double z_at_0 = solve(0.0);
  const double z_at_1 = solve(1.0);
  solve((apex - z_at_0) / (z_at_1 - z_at_0));
}

TipState SwingPlan::evaluate(double s) const {
  s = std::clamp(s, bounds_[0], bounds_[static_cast<std::size_t>(count_)]);
  int i = 0;
  while (i < count_ - 1 && s >= bounds_[static_cast<std::size_t>(i) + 1]) ++i;
  const double span = bounds_[static_cast<std::size_t>(i) + 1] - bounds_[static_cast<std::size_t>(i)];
  const double w = (s - bounds_[static_cast<std::size_t>(i)]) / span;
  const double t = span / rate_;  // the curve's duration, s
  return descending() ? stateOn(descent_, w, t) : stateOn(curves_[static_cast<std::size_t>(i)], w, t);
}

}  // namespace leggo::trajectory
