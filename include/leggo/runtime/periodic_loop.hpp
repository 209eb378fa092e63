#pragma once
// A periodic loop on absolute deadlines (clock_nanosleep, CLOCK_MONOTONIC):
// the period does not drift with the work done in it, and each wake-up's
// lateness and each overrun are recorded. Use with enableRealTime().

#include <cstdint>
#include <ctime>
#include <vector>

namespace leggo::runtime {

struct LoopStatistics {
  std::uint64_t periods = 0;          ///< wake-ups (periods that ran)
  std::uint64_t overruns = 0;         ///< times the work did not finish before the next deadline
  std::uint64_t skipped_periods = 0;  ///< deadlines passed over by those overruns: periods that never ran
  double jitter_p50_us = 0, jitter_p99_us = 0, jitter_max_us = 0;  ///< wake-up lateness
};

/// What a period whose work overran the next deadline does.
enum class OverrunPolicy {
  Skip,     ///< skip to the next deadline still ahead (no burst of late periods; a gap of up to two periods)
  RunLate,  ///< run the missed period at once, then keep the old phase; more than a period behind skips the rest
            ///< (a bus driver: the other side waits for every state, a skipped one reads as silence)
};

class PeriodicLoop {
 public:
  /// `expected_periods` sizes the lateness record up front (no allocation in the loop).
  PeriodicLoop(double period_s, std::size_t expected_periods, OverrunPolicy policy = OverrunPolicy::Skip);

  /// Sleep until the next deadline; returns the lateness of this wake-up, s.
  double wait();
  LoopStatistics statistics() const;
  double period() const { return period_; }

 private:
  double period_;
  OverrunPolicy policy_;
  timespec next_{};
  std::vector<double> lateness_us_;
  std::uint64_t periods_ = 0, overruns_ = 0, skipped_ = 0;
};

}  // namespace leggo::runtime
