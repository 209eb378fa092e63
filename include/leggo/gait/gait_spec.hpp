#pragma once
// A gait is data (config/gaits.yaml): each leg's phase offset in the step
// cycle, the duty factor (share of the cycle in stance) and how swing splits
// into liftoff, midswing and touchdown.

#include <array>
#include <string>
#include <string_view>

#include "leggo/model/robot_model.hpp"
#include "leggo/gait/swing_split.hpp"

namespace leggo::gait {

struct GaitSpec {
  std::string name;
  double duty_factor = 0.5;                        ///< (0, 1)
  std::array<double, model::kNumLegs> offset{};    ///< [0, 1), per leg in LegId order
  SwingSplit split;                    ///< fractions of swing, sum 1
};

/// The four signals of the paper's gait generator.
enum class Signal : unsigned char { Stance, Liftoff, Midswing, Touchdown };
std::string_view toString(Signal s);

}  // namespace leggo::gait
