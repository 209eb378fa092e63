#pragma once
// A fixed delay of whole control ticks: push this tick's value, get the one
// pushed `delay` ticks ago (before that many pushes: the first value). A ring
// buffer of fixed size, so a control tick allocates nothing.

#include <array>
#include <cstddef>

namespace leggo::sim {

template <typename T, int kMaxDelay>
class DelayLine {
 public:
  explicit DelayLine(int delay = 0) : delay_(delay) {}

  /// Forget the past: the next push fills it.
  void reset() { empty_ = true; }

  const T& push(const T& value) {
    if (empty_) {
      slots_.fill(value);
      head_ = 0;
      empty_ = false;
    } else {
      head_ = (head_ + 1) % kSlots;
      slots_[static_cast<std::size_t>(head_)] = value;
    }
    return slots_[static_cast<std::size_t>((head_ - delay_ + kSlots) % kSlots)];
  }

 private:
  static constexpr int kSlots = kMaxDelay + 1;
  std::array<T, static_cast<std::size_t>(kSlots)> slots_{};
  int delay_;
  int head_ = 0;
  bool empty_ = true;
};

}  // namespace leggo::sim
