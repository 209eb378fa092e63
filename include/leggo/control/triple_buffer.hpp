#pragma once
// A single-producer, single-consumer handoff of a fixed-size value between
// two threads, wait-free on both sides: three slots, one the producer fills,
// one the consumer reads, one between them. Publishing swaps the filled
// slot with the middle one; taking swaps the middle one with the read one
// when it holds something newer. Neither side ever waits for, locks out or
// copies from the other, and nothing allocates after construction: what
// the control tick needs to hand work to a planner thread and take its
// plans back.
#include <array>
#include <atomic>
#include <cstdint>

namespace leggo::control {

template <class T>
class TripleBuffer {
 public:
  /// The producer's slot: fill it, then publish().
  T& writeSlot() { return slots_[write_]; }

  /// Makes the filled slot the latest; the producer gets another to fill.
  void publish() {
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = static_cast<std::uint8_t>(old & kIndex);
  }

  /// Consumer: takes the latest published value, if one came since the
  /// last take. Whether it did.
  bool take() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    read_ = static_cast<std::uint8_t>(middle_.exchange(read_, std::memory_order_acq_rel) & kIndex);
    return true;
  }

  /// The consumer's slot: the value last taken (a default T before any).
  const T& readSlot() const { return slots_[read_]; }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0, read_ = 1;
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace leggo::control
