#pragma once
// Real-time process setup for the control loop: lock memory (no page faults
// in a tick) and run under SCHED_FIFO. Both need privileges; without them the
// program works all the same and says so.

#include <string>

namespace leggo::runtime {

struct RealTimeStatus {
  bool memory_locked = false;
  bool fifo = false;
  int priority = 0;
  std::string message;  ///< what was not granted, and why; empty when all was
};

/// Try mlockall(MCL_CURRENT | MCL_FUTURE) and SCHED_FIFO at `priority` for the calling thread.
RealTimeStatus enableRealTime(int priority = 80);

}  // namespace leggo::runtime
