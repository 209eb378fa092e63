#include "leggo/runtime/command_arbiter.hpp"

#include <algorithm>

namespace leggo::runtime {

void CommandArbiter::remember(const WriterId& writer) {
  const auto end = seen_.begin() + static_cast<std::ptrdiff_t>(n_seen_);
  if (std::find(seen_.begin(), end, writer) != end || n_seen_ == seen_.size()) return;
  seen_[n_seen_++] = writer;
  counters_.writers_seen = n_seen_;
}

bool CommandArbiter::offer(const WriterId& writer, double now) {
  remember(writer);
  if (has_owner_ && writer == owner_) {
    owner_last_ = now;
    ++counters_.accepted;
    return true;
  }
  if (has_owner_ && now - owner_last_ < takeover_after_) {
    ++counters_.other_writer;
    return false;
  }
  if (has_owner_) ++counters_.handovers;
  has_owner_ = true;
  owner_ = writer;
  owner_last_ = now;
  ++counters_.accepted;
  return true;
}

}  // namespace leggo::runtime
