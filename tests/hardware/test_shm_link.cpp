// The shared-memory link between a drive driver and the controller, over a
// real iceoryx RouDi (started here when none runs; CTest gives these tests a
// lock of their own, tests/CMakeLists.txt). Both ends live in this process:
// iceoryx routes them through shared memory all the same. Wrong versions are
// sent by a plain iceoryx publisher — a writer independent of the link's.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "iceoryx_posh/popo/publisher.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "leggo/hardware/shm_link.hpp"

extern char** environ;

namespace leggo::hardware {
namespace {

// Starts iox-roudi for the test program if none runs, and stops what it
// started — at exit, after iceoryx's runtime (a static made later, so gone
// earlier) has said goodbye to it: a runtime outliving its RouDi aborts.
pid_t g_roudi = 0;
void stopRoudi() {
  if (g_roudi <= 0) return;
  kill(g_roudi, SIGINT);
  int status = 0;
  waitpid(g_roudi, &status, 0);
}

class RoudiEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (roudiRunning()) return;
    char prog[] = "iox-roudi";
    char level[] = "-l";
    char warn[] = "warning";
    char* argv[] = {prog, level, warn, nullptr};
    posix_spawn_file_actions_t quiet;
    posix_spawn_file_actions_init(&quiet);
    posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    const int rc = posix_spawnp(&g_roudi, "iox-roudi", &quiet, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&quiet);
    ASSERT_EQ(rc, 0) << "cannot start iox-roudi (Debian package iceoryx; scripts/install-deps)";
    std::atexit(stopRoudi);
    for (int i = 0; i < 100 && !roudiRunning(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(roudiRunning()) << "iox-roudi did not come up in 5 s";
  }
};
const auto* const kRoudi = ::testing::AddGlobalTestEnvironment(new RoudiEnvironment);

void join() { joinSharedMemory("leggo-test-shm-link"); }

// RouDi connects a new subscriber to a publisher asynchronously.
template <class Ready>
bool within2s(Ready ready) {
  for (int i = 0; i < 200; ++i) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::uint64_t sendState(DriverLink& d, double q0) {
  StateMessage* m = d.loanState();
  if (m == nullptr) return 0;
  m->q[0] = q0;
  m->time = q0;
  return d.publishState();
}

TEST(ShmLink, StatesAndCommandsCrossAndTheNewestWins) {
  join();
  DriverLink driver("test_cross");
  ControllerLink controller("test_cross");
  ASSERT_TRUE(within2s([&] { return driver.controllerConnected() && controller.driverConnected(); }));
  // Three states before the controller looks: it gets the newest, whole.
  for (int k = 1; k <= 3; ++k) ASSERT_EQ(sendState(driver, 0.1 * k), static_cast<std::uint64_t>(k));
  const StateMessage* s = controller.waitState(1.0);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->sequence, 3u);
  EXPECT_DOUBLE_EQ(s->q[0], 0.3);
  EXPECT_EQ(s->version, kWireVersion);
  EXPECT_GT(s->stamp_ns, 0);
  EXPECT_LE(s->stamp_ns, monotonicNanoseconds());
  EXPECT_EQ(controller.waitState(0.0), nullptr) << "nothing new since";
  LinkCounters c = controller.counters();
  EXPECT_EQ(c.received, 3u);
  EXPECT_EQ(c.superseded, 2u);
  EXPECT_EQ(c.lost, 0u);
  // The answer carries the state's sequence number.
  CommandMessage* cmd = controller.loanCommand();
  ASSERT_NE(cmd, nullptr);
  cmd->answers = s->sequence;
  cmd->tau[17] = -4.5;
  ASSERT_EQ(controller.publishCommand(), 1u);
  const CommandMessage* got = driver.waitCommand(1.0);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->answers, 3u);
  EXPECT_DOUBLE_EQ(got->tau[17], -4.5);
  EXPECT_EQ(got->mode, CommandMode::Torque);
}

TEST(ShmLink, CountsLostMessagesWrongVersionsAndRestarts) {
  join();
  ControllerLink controller("test_counts");
  {
    DriverLink driver("test_counts");
    ASSERT_TRUE(within2s([&] { return controller.driverConnected(); }));
    sendState(driver, 1.0);
    ASSERT_NE(controller.waitState(1.0), nullptr);
    // Twelve more than the reader takes: its queue (8) drops the oldest four.
    for (int k = 0; k < 12; ++k) sendState(driver, 2.0 + k);
    const StateMessage* s = controller.waitState(1.0);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->sequence, 13u);
    const LinkCounters c = controller.counters();
    EXPECT_EQ(c.lost, 4u) << "sequence 2..5 never arrived";
    EXPECT_EQ(c.superseded, 7u) << "6..12 arrived behind 13";
  }
  // Another writer of another wire version: refused, counted.
  {
    iox::popo::Publisher<StateMessage> raw({"leggo", "test_counts", "state"});
    ASSERT_TRUE(within2s([&] { return raw.hasSubscribers(); }));
    StateMessage alien;
    alien.version = kWireVersion + 1;
    alien.sequence = 100;
    ASSERT_FALSE(raw.publishCopyOf(alien).has_error());
    EXPECT_EQ(controller.waitState(1.0), nullptr) << "a message of another version must not be used";
    EXPECT_EQ(controller.counters().wrong_version, 1u);
  }
  // The driver restarts: its sequence begins again at 1.
  DriverLink again("test_counts");
  ASSERT_TRUE(within2s([&] { return again.controllerConnected(); }));
  sendState(again, 9.0);
  const StateMessage* s = controller.waitState(1.0);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->sequence, 1u);
  EXPECT_EQ(controller.counters().restarts, 1u);
}

TEST(ShmLink, AWaitWithNothingSentTimesOutEmptyHanded) {
  join();
  ControllerLink controller("test_timeout");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(controller.waitState(0.05), nullptr);
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.045);
}

TEST(ShmLink, AnExchangeAllocatesNothing) {
  join();
  DriverLink driver("test_alloc");
  ControllerLink controller("test_alloc");
  ASSERT_TRUE(within2s([&] { return driver.controllerConnected() && controller.driverConnected(); }));
  auto exchange = [&](int k) {
    sendState(driver, k);
    const StateMessage* s = controller.waitState(1.0);
    CommandMessage* c = controller.loanCommand();
    if (s == nullptr || c == nullptr) return false;
    c->answers = s->sequence;
    controller.publishCommand();
    const CommandMessage* got = driver.waitCommand(1.0);
    return got != nullptr && got->answers == s->sequence;
  };
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(exchange(k));  // warm-up
  // This thread's allocations: both ends exchange on it. iceoryx's runtime
  // sends RouDi a keep-alive every 300 ms from a thread of its own, which
  // allocates (a process-wide count saw 7 under ASan in a loaded CI run).
  diagnostics::ThreadAllocationCounter counter;
  bool all = true;
  for (int k = 0; k < 1000; ++k) all = exchange(k) && all;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(all);
  EXPECT_EQ(controller.counters().lost, 0u);
  EXPECT_EQ(driver.counters().lost, 0u);
}

TEST(ShmLink, ANameIceoryxCannotCarryIsRefusedWithTheLimit) {
  join();
  try {
    ControllerLink c(std::string(101, 'x'));
    ADD_FAILURE() << "accepted";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("1 to 100 characters"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DriverLink(""), LinkError);
}

// One driver and one controller per link: two drivers both answered every
// command and the controller counted their interleaved sequences as
// thousands of restarts. The second of either end is refused, naming the
// first; once the first has gone the link is free again.
TEST(ShmLink, ASecondDriverOrControllerOnALinkIsRefusedNamingTheFirst) {
  join();
  const std::string me = "PID " + std::to_string(::getpid());
  {
    DriverLink first("test_one_each");
    try {
      DriverLink second("test_one_each");
      ADD_FAILURE() << "a second driver joined the link";
    } catch (const LinkError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("already has a driver: " + me + " (leggo-test-shm-link"), std::string::npos) << what;
      EXPECT_NE(what.find("this driver (leggo-test-shm-link, " + me + ") is refused"), std::string::npos) << what;
    }
    ControllerLink controller("test_one_each");  // the other end is still free
    try {
      ControllerLink again("test_one_each");
      ADD_FAILURE() << "a second controller joined the link";
    } catch (const LinkError& e) {
      EXPECT_NE(std::string(e.what()).find("is already served by a controller: " + me), std::string::npos) << e.what();
    }
    // The refusals left the first pair working.
    ASSERT_TRUE(within2s([&] { return first.controllerConnected() && controller.driverConnected(); }));
    ASSERT_EQ(sendState(first, 0.5), 1u);
    const StateMessage* s = controller.waitState(1.0);
    ASSERT_NE(s, nullptr);
    EXPECT_DOUBLE_EQ(s->q[0], 0.5);
  }
  EXPECT_FALSE(std::filesystem::exists(linkLockPath("test_one_each", "driver"))) << "the lock outlived its driver";
  DriverLink next("test_one_each");  // free again
  EXPECT_TRUE(std::filesystem::exists(linkLockPath("test_one_each", "driver")));
}

TEST(ShmLink, TheDefaultLinkIsTheUsersOwnAndANameMustBePlain) {
  EXPECT_EQ(defaultLinkName(), "leggo-" + std::to_string(::getuid()));
  join();
  for (const std::string bad : {"../etc", "a/b", ".hidden", "tab\there", "sp ace"}) {
    try {
      DriverLink d(bad);
      ADD_FAILURE() << "accepted the link name '" << bad << "'";
    } catch (const LinkError& e) {
      EXPECT_NE(std::string(e.what()).find("letters, digits and ._-"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace leggo::hardware
