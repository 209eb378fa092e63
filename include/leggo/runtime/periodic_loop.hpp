#pragma once
// A periodic loop on absolute deadlines (clock_nanosleep, CLOCK_MONOTONIC):
// the period does not drift with the work done in it, and each wake-up's
// lateness and each overrun are recorded. Use with enableRealTime().

#include <cstdint>
#include <ctime>
#include <vector>

namespace leggo::runtime {

struct LoopStatistics {
  std::uint64_t periods = 0;
  std::uint64_t overruns = 0;  ///< work that did not finish before the next deadline
  double jitter_p50_us = 0, jitter_p99_us = 0, jitter_max_us = 0;  ///< wake-up lateness
};

class PeriodicLoop {
 public:
  /// `expected_periods` sizes the lateness record up front (no allocation in the loop).
  PeriodicLoop(double period_s, std::size_t expected_periods);

  /// Sleep until the next deadline; returns the lateness of this wake-up, s.
  double wait();
  LoopStatistics statistics() const;
  double period() const { return period_; }

 private:
  double period_;
  timespec next_{};
  std::vector<double> lateness_us_;
  std::uint64_t periods_ = 0, overruns_ = 0;
};

}  // namespace leggo::runtime
