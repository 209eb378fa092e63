#include "leggo/runtime/command_guard.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::runtime {

bool isAbsurdCommand(const trajectory::Twist& twist, const CommandLimits& limits) {
  return std::hypot(twist.vx, twist.vy) > kAbsurdCommandFactor * limits.max_linear ||
         std::abs(twist.wz) > kAbsurdCommandFactor * limits.max_angular;
}

bool CommandGuard::submit(const trajectory::Twist& twist, double now) {
  if (!std::isfinite(twist.vx) || !std::isfinite(twist.vy) || !std::isfinite(twist.wz) ||
      isAbsurdCommand(twist, limits_)) {
    ++counters_.rejected;
    return false;
  }
  trajectory::Twist t = twist;
  bool clamped = false;
  const double linear = std::hypot(t.vx, t.vy);
  if (linear > limits_.max_linear) {
    t.vx *= limits_.max_linear / linear;
    t.vy *= limits_.max_linear / linear;
    clamped = true;
  }
  if (std::abs(t.wz) > limits_.max_angular) {
    t.wz = std::copysign(limits_.max_angular, t.wz);
    clamped = true;
  }
  if (clamped) ++counters_.clamped;
  ++counters_.accepted;
  twist_ = t;
  last_valid_ = now;
  timed_out_ = false;
  return true;
}

trajectory::Twist CommandGuard::current(double now) {
  if (!timed_out_ && now - last_valid_ > limits_.timeout) {
    timed_out_ = true;
    ++counters_.timeouts;
  }
  return timed_out_ ? trajectory::Twist{} : twist_;
}

}  // namespace leggo::runtime
