#pragma once
// Two senders on one link, told from one sender that restarted. A driver
// that restarts begins its sequence numbers again at 1: one "restart" on
// the receiving side. Two drivers publishing on one link (one that did not
// go through DriverLink's lock) turn each other's sequence back every
// period: restarts several times a second. Plain logic on the link's
// counters, so it is tested without iceoryx; allocation-free.

#include <cstdint>

namespace leggo::hardware {

class SenderWatch {
 public:
  /// This many restarts within one window are two senders.
  static constexpr int kRestarts = 3;
  static constexpr std::int64_t kWindowNs = 1'000'000'000;

  /// `restarts`: the link's restart count now (LinkCounters::restarts);
  /// `now_ns`: the monotonic clock. True from the update at which two
  /// senders are evident on (it stays true).
  bool update(std::uint64_t restarts, std::int64_t now_ns) {
    if (two_ || restarts == seen_) return two_;
    if (now_ns - window_start_ns_ > kWindowNs) {
      window_start_ns_ = now_ns;
      in_window_ = 0;
    }
    in_window_ += static_cast<int>(restarts - seen_);
    seen_ = restarts;
    two_ = in_window_ >= kRestarts;
    return two_;
  }
  bool twoSenders() const { return two_; }
  /// Restarts counted in the window that decided it.
  int restartsInWindow() const { return in_window_; }

 private:
  std::uint64_t seen_ = 0;
  std::int64_t window_start_ns_ = -kWindowNs - 1;
  int in_window_ = 0;
  bool two_ = false;
};

}  // namespace leggo::hardware
