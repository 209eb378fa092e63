// Two drivers on one link against one driver that restarted (serve's last
// guard, for a second sender that bypasses DriverLink's lock): the link's
// restart count fed as two senders' interleaved sequences make it, each
// period, and as one driver restarting now and then.
#include <gtest/gtest.h>

#include <cstdint>

#include "leggo/hardware/sender_watch.hpp"

namespace leggo::hardware {
namespace {

constexpr std::int64_t kPeriodNs = 1'250'000;  // 800 Hz

TEST(SenderWatch, ARestartNowAndThenIsOneDriver) {
  SenderWatch w;
  std::uint64_t restarts = 0;
  for (int k = 0; k < 8000; ++k) {  // ten seconds; a restart every 2.5 s
    if (k % 2000 == 1999) ++restarts;
    EXPECT_FALSE(w.update(restarts, k * kPeriodNs)) << k;
  }
  // Two restarts close together (a driver that crashed twice), well after the last: not yet two senders.
  EXPECT_FALSE(w.update(restarts + 2, 10000 * kPeriodNs));
  // A third within the second: two senders.
  EXPECT_TRUE(w.update(restarts + 3, 10400 * kPeriodNs));
}

TEST(SenderWatch, InterleavedSequencesAreTwoSendersAtTheThirdRestart) {
  SenderWatch w;
  std::uint64_t restarts = 0;
  int decided_at = -1;
  for (int k = 0; k < 100 && decided_at < 0; ++k) {
    ++restarts;  // each state of the second sender turns the sequence back
    if (w.update(restarts, k * kPeriodNs)) decided_at = k;
  }
  EXPECT_EQ(decided_at, SenderWatch::kRestarts - 1);
  EXPECT_TRUE(w.twoSenders());
  EXPECT_EQ(w.restartsInWindow(), SenderWatch::kRestarts);
  EXPECT_TRUE(w.update(restarts, 200 * kPeriodNs)) << "once two senders, always (the robot stays stopped)";
}

}  // namespace
}  // namespace leggo::hardware
