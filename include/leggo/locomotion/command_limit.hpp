#pragma once
// How a commanded twist was limited: the limiter that scaled it down, by how
// much, and the largest scale of the request the limits allow.

#include "leggo/trajectory/tip_state.hpp"

namespace leggo::locomotion {

using trajectory::Twist;

enum class Limiter : unsigned char { None, Workspace, JointSpeed, Invalid };
const char* toString(Limiter l);

struct CommandLimit {
  Twist requested;
  Twist limited;
  Limiter limiter = Limiter::None;  ///< what scaled it down, if anything
  double scale = 1.0;               ///< limited = scale × requested
  /// The largest scale of `requested` the limits allow, and which limit sets
  /// it (infinite for a zero request, which every limit allows).
  double boundary = 1.0;
  Limiter binding = Limiter::None;
  /// Hz, the step frequency the limits are for (while a raised frequency is
  /// still ramping up, the one reached so far).
  double frequency = 0.0;
  bool clamped() const { return limiter != Limiter::None; }
};

}  // namespace leggo::locomotion
