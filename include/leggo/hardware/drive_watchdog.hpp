#pragma once
// The drive side's watchdog: what a drive must do when the controller stops
// commanding — a crashed process, a cable, a hung loop. After `timeout_s`
// without a command (or when the controller itself asks to damp), the
// joints are damped (τ = −d·q̇) instead of holding the last torque, which on
// a standing robot would keep pushing wherever the last tick wanted. A new
// command ends it. Plain arithmetic on stamps: no clock, no allocation.

#include <cstdint>

namespace leggo::hardware {

class DriveWatchdog {
 public:
  DriveWatchdog(double timeout_s, double damping) : timeout_ns_(static_cast<std::int64_t>(timeout_s * 1e9)), damping_(damping) {}

  /// A command arrived at `now_ns` (CLOCK_MONOTONIC).
  void commanded(std::int64_t now_ns) {
    last_command_ns_ = now_ns;
    commanded_ = true;
  }

  /// Whether to damp at `now_ns`: no command yet, or none for longer than the timeout.
  /// Counts each change into damping and keeps how long the silence was when it tripped,
  /// and at the check before (how late the trip came is the caller's loop, not this:
  /// a loop that stalls checks late, and the check before shows the watchdog was not).
  bool mustDamp(std::int64_t now_ns) {
    const bool silent = !commanded_ || now_ns - last_command_ns_ > timeout_ns_;
    if (silent && !damping_now_ && commanded_) {
      ++trips_;
      last_trip_silence_ns_ = now_ns - last_command_ns_;
      check_before_trip_silence_ns_ = last_check_ns_ - last_command_ns_;
    }
    damping_now_ = silent;
    last_check_ns_ = now_ns;
    return silent;
  }

  /// τ = −d·q̇ for `n` joints.
  void damp(const double* qd, double* tau, int n) const {
    for (int j = 0; j < n; ++j) tau[j] = -damping_ * qd[j];
  }

  std::uint64_t trips() const { return trips_; }  ///< times commands stopped after having come
  double lastTripSilence() const { return 1e-9 * static_cast<double>(last_trip_silence_ns_); }  ///< s
  /// s; the silence at the check before the last trip (≤ the timeout; negative if a command came between).
  double checkBeforeLastTripSilence() const { return 1e-9 * static_cast<double>(check_before_trip_silence_ns_); }
  double timeout() const { return 1e-9 * static_cast<double>(timeout_ns_); }

 private:
  std::int64_t timeout_ns_;
  double damping_;
  std::int64_t last_command_ns_ = 0;
  bool commanded_ = false;
  bool damping_now_ = true;
  std::uint64_t trips_ = 0;
  std::int64_t last_trip_silence_ns_ = 0;
  std::int64_t last_check_ns_ = 0;
  std::int64_t check_before_trip_silence_ns_ = 0;
};

}  // namespace leggo::hardware
