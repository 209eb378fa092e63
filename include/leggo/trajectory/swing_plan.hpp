#pragma once
// Swing: three linked quartic Bézier curves — liftoff, midswing, touchdown —
// from the tip's state at liftoff to the touchdown foothold, C² at both ends
// and at both joins. With stance these are the paper's four curves per leg
// (stance is integrated exactly; see stance_motion.hpp).
//
// Control points, curve by curve (A = liftoff, B = midswing, C = touchdown;
// T_k is a curve's duration in seconds; a quartic's end derivatives are
// B'(0) = 4 (P1 − P0)/T and B''(0) = 12 (P2 − 2 P1 + P0)/T²):
//   A0 = p0                              position at liftoff        (C0 to stance)
//   A1 = A0 + v0 T_A / 4                 velocity at liftoff        (C1 to stance)
//   A2 = 2 A1 − A0 + a0 T_A² / 12        acceleration at liftoff    (C2 to stance)
//   A4 = B0 = lift point                 free: the foot has cleared the ground
//   A3, B1                               C1 and C2 across the A|B join (closed form)
//   B2                                   free: set so mid-swing reaches swing height
//   B3, C1                               C1 and C2 across the B|C join (closed form)
//   B4 = C0 = approach point             free: above the foothold, before descent
//   C2 = 2 C3 − C4 + a1 T_C² / 12        acceleration at touchdown  (C2 to stance)
//   C3 = C4 − v1 T_C / 4                 velocity at touchdown      (C1 to stance)
//   C4 = p1                              the touchdown foothold     (C0 to stance)
//
// Replanning (the command, the step frequency or the gait changed in
// mid-swing) starts from the tip's current position, velocity and
// acceleration and keeps the remaining joins, so the trajectory stays C².
// Inside the touchdown curve one quartic cannot meet six end conditions, so
// its remnant becomes a quintic that meets them all (the foothold, its
// velocity and its acceleration); replanned towards the same target it is
// the same curve, so repeated replans follow one path. A curve
// remnant shorter than a quarter of its curve is merged into the next, so
// that no control polygon collapses.

#include <array>

#include "leggo/gait/swing_split.hpp"
#include "leggo/trajectory/bezier.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::trajectory {

using gait::SwingSplit;

struct SwingTarget {
  TipState touchdown;        ///< foothold and the stance velocity/acceleration it lands with
  Eigen::Vector3d liftoff_point = Eigen::Vector3d::Zero();  ///< where this swing left the ground
  double swing_height = 0.0; ///< m above the higher of liftoff point and foothold
};

class SwingPlan {
 public:
  /// Plan from `start` at swing progress `s0` ∈ [0, 1) to the target. `rate`
  /// is ds/dt (1/s): the swing lasts 1/rate seconds in all.
  void plan(const TipState& start, double s0, double rate, const SwingSplit& split,
            const SwingTarget& target);

  /// Tip state at swing progress s ∈ [s0, 1] (clamped).
  TipState evaluate(double s) const;

  /// Quartic curves of the plan (one quintic instead when descending()).
  int curveCount() const { return count_; }
  /// Only the touchdown curve's remnant is left (the foothold is being
  /// approached): then the plan is one quintic.
  bool descending() const { return count_ == 1; }
  const QuarticBezier& curve(int i) const { return curves_[static_cast<std::size_t>(i)]; }
  /// Progress at which curve i begins and ends.
  double curveStart(int i) const { return bounds_[static_cast<std::size_t>(i)]; }
  double curveEnd(int i) const { return bounds_[static_cast<std::size_t>(i) + 1]; }
  double rate() const { return rate_; }
  const SwingTarget& target() const { return target_; }

 private:
  std::array<QuarticBezier, 3> curves_{};
  QuinticBezier descent_{};
  std::array<double, 4> bounds_{};
  int count_ = 0;
  double rate_ = 1.0;
  SwingTarget target_{};
};

}  // namespace leggo::trajectory
