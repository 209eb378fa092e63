#pragma once
// Who may command the robot when several DDS writers publish on cmd_vel.
//
// Rule: the first writer to send a valid twist owns cmd_vel until it has
// been silent for `takeover_after` seconds; samples of other writers in that
// time are ignored and counted; after it, the next writer to send takes over.
// Why not twist_mux's priorities: those rank *topics* (joystick over
// navigation), and here every writer shares one topic with no priority to
// read. Letting the most recent writer win (what a plain subscriber does)
// interleaves +0.5 and −0.5 m/s from two publishers into a robot that
// jitters in place; first-owner-wins gives one consistent source and hands
// over cleanly when the operator stops. A writer that floods invalid samples
// cannot take ownership: the arbiter only sees samples that passed
// validation. Allocation-free after construction; no clock of its own.

#include <array>
#include <cstdint>

namespace leggo::runtime {

using WriterId = std::array<std::uint8_t, 16>;  ///< a DDS writer's GUID (instance handle)

struct ArbiterCounters {
  std::uint64_t accepted = 0;      ///< valid samples from the owner
  std::uint64_t other_writer = 0;  ///< valid samples ignored: another writer owned cmd_vel
  std::uint64_t handovers = 0;     ///< times ownership moved to another writer
  std::uint64_t writers_seen = 0;  ///< distinct writers that sent a valid sample (counted up to 16)
};

class CommandArbiter {
 public:
  explicit CommandArbiter(double takeover_after_s) : takeover_after_(takeover_after_s) {}

  /// A valid sample from `writer` at monotonic time `now` (s). True when it
  /// is the owner's (or takes ownership) and should be used.
  bool offer(const WriterId& writer, double now);

  const ArbiterCounters& counters() const { return counters_; }
  const WriterId& owner() const { return owner_; }

 private:
  void remember(const WriterId& writer);

  double takeover_after_;
  bool has_owner_ = false;
  WriterId owner_{};
  double owner_last_ = 0.0;
  ArbiterCounters counters_;
  std::array<WriterId, 16> seen_{};
  std::size_t n_seen_ = 0;
};

}  // namespace leggo::runtime
