// closeLinkWithin: a link's close that returns is waited for; one that
// blocks (iceoryx 2.0 on a port whose lock a killed process holds) ends the
// process after the grace with the code the command meant to end with.
// Plain callables stand in for the link: no RouDi is needed.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "leggo/hardware/shm_link.hpp"

namespace leggo::hardware {
namespace {

TEST(LinkClose, AClosingThatReturnsIsWaitedForAndTheProgramGoesOn) {
  bool closed = false;
  closeLinkWithin(5.0, 7, "leggo test", [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    closed = true;
  });
  EXPECT_TRUE(closed);
}

TEST(LinkClose, AClosingThatBlocksEndsTheProcessWithTheCommandsCodeAndSaysWhy) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(closeLinkWithin(0.2, 3, "leggo test",
                              [] {
                                for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
                              }),
              ::testing::ExitedWithCode(3), "leggo test: the shared-memory link did not close within 0.2 s.*restart iox-roudi");
}

}  // namespace
}  // namespace leggo::hardware
