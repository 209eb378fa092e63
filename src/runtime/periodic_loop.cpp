#include "leggo/runtime/periodic_loop.hpp"

#include <algorithm>
#include <cerrno>

#include "leggo/diagnostics/percentile.hpp"

namespace leggo::runtime {
namespace {

constexpr long kNanos = 1000000000L;

double seconds(const timespec& t) { return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec); }

void advance(timespec& t, long nanos) {
  t.tv_nsec += nanos;
  while (t.tv_nsec >= kNanos) {
    t.tv_nsec -= kNanos;
    ++t.tv_sec;
  }
}

}  // namespace

PeriodicLoop::PeriodicLoop(double period_s, std::size_t expected_periods, OverrunPolicy policy)
    : period_(period_s), policy_(policy) {
  lateness_us_.reserve(expected_periods);
  clock_gettime(CLOCK_MONOTONIC, &next_);
}

double PeriodicLoop::wait() {
  const long step = static_cast<long>(period_ * 1e9);
  advance(next_, step);
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (seconds(now) > seconds(next_)) {
    ++overruns_;
    if (policy_ == OverrunPolicy::RunLate) {
      // Run this late period now; only whole periods beyond it are skipped.
      while (seconds(now) > seconds(next_) + period_) {
        advance(next_, step);
        ++skipped_;
      }
      const double late = seconds(now) - seconds(next_);
      ++periods_;
      if (lateness_us_.size() < lateness_us_.capacity()) lateness_us_.push_back(1e6 * late);
      return late;
    }
    // Skip ahead rather than run a burst of late periods back to back.
    while (seconds(now) > seconds(next_)) {
      advance(next_, step);
      ++skipped_;
    }
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
  }
  clock_gettime(CLOCK_MONOTONIC, &now);
  const double late = seconds(now) - seconds(next_);
  ++periods_;
  if (lateness_us_.size() < lateness_us_.capacity()) lateness_us_.push_back(1e6 * late);
  return late;
}

LoopStatistics PeriodicLoop::statistics() const {
  LoopStatistics s;
  s.periods = periods_;
  s.overruns = overruns_;
  s.skipped_periods = skipped_;
  if (lateness_us_.empty()) return s;
  s.jitter_p50_us = diagnostics::percentile(lateness_us_, 0.5);
  s.jitter_p99_us = diagnostics::percentile(lateness_us_, 0.99);
  s.jitter_max_us = diagnostics::percentile(lateness_us_, 1.0);
  return s;
}

}  // namespace leggo::runtime
