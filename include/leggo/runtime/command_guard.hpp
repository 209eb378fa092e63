#pragma once
// Safety on the command path (from the autonomy computer, a keyboard, or a
// scenario): a twist with NaN or infinity is rejected and counted; so is one
// beyond kAbsurdCommandFactor times the limits (vx = 1e308 is a corrupt or
// hostile sample, not a wish to walk at top speed); one beyond the limits
// but within that is clamped and counted; no valid twist for `timeout`
// seconds is a lost link: the command decays to zero (the Locomotion
// Engine's ramps then decelerate the robot and it stands). Allocation-free.

#include <cstdint>

#include "leggo/config/runtime_params.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::runtime {


/// A twist whose planar speed or yaw rate exceeds this many times its limit
/// has no physical meaning for the robot: rejected, like NaN.
inline constexpr double kAbsurdCommandFactor = 10.0;

/// Whether `twist` (vx, vy, wz) is beyond kAbsurdCommandFactor × `limits`.
bool isAbsurdCommand(const trajectory::Twist& twist, const CommandLimits& limits);

struct CommandCounters {
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;  ///< NaN or infinite, or beyond kAbsurdCommandFactor × the limits
  std::uint64_t clamped = 0;   ///< beyond the limits
  std::uint64_t timeouts = 0;  ///< times the watchdog stopped the robot
};

class CommandGuard {
 public:
  explicit CommandGuard(const CommandLimits& limits) : limits_(limits) {}

  /// A twist arrived at time `now`. Returns false if it was rejected.
  bool submit(const trajectory::Twist& twist, double now);
  /// The twist to walk at time `now` (zero once the watchdog has fired).
  trajectory::Twist current(double now);

  const CommandCounters& counters() const { return counters_; }
  bool timedOut() const { return timed_out_; }

 private:
  CommandLimits limits_;
  CommandCounters counters_;
  trajectory::Twist twist_;
  double last_valid_ = -1e300;
  bool timed_out_ = true;  // nothing received yet: stand
};

}  // namespace leggo::runtime
