#pragma once
// Which feet a gait keeps on the ground over its cycle, and whether they hold
// the robot up statically at the nominal stance. Leg i is in stance while
// frac(φ − offset_i) < duty_factor (the Gait Generator's rule), so the stance
// set only changes at the 12 phases offset_i and offset_i + β: evaluating the
// midpoint of every interval between them is exact, not a sampling.
// Used when a gait table is loaded; not in the control tick.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "leggo/gait/gait_spec.hpp"

namespace leggo::gait {

struct SupportInterval {
  double from = 0.0, to = 0.0;                  ///< phase, cycles
  std::array<bool, model::kNumLegs> stance{};   ///< per leg, LegId order
  int count = 0;                                ///< feet down
};

/// The stance sets over one cycle, in phase order, covering [0, 1).
std::vector<SupportInterval> supportIntervals(const GaitSpec& gait);

/// The fewest feet down at any phase.
int minimumSupport(const GaitSpec& gait);

/// Over the cycle, the smallest signed distance (m) from `com` to the edges
/// of the convex hull of the stance footholds: positive when the point is
/// inside every support polygon, negative (or −inf with fewer than three
/// feet down) when the robot would tip at some phase. `phase` gets the worst.
double staticStabilityMargin(const GaitSpec& gait, const std::array<Eigen::Vector2d, model::kNumLegs>& footholds,
                             const Eigen::Vector2d& com, double* phase = nullptr);

}  // namespace leggo::gait
