#pragma once
// Safety on the command path (from the autonomy computer, a keyboard, or a
// scenario): a twist with NaN or infinity is rejected and counted; one beyond
// the limits is clamped and counted; no valid twist for `timeout` seconds
// is a lost link: the command decays to zero (the Locomotion Engine's ramps
// then decelerate the robot and it stands). Allocation-free.

#include <cstdint>

#include "leggo/runtime/runtime_params.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::runtime {


struct CommandCounters {
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;  ///< NaN or infinite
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
