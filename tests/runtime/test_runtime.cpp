// Runtime pieces: the command guard's counts and watchdog, the periodic
// loop's deadlines (lower bounds only: no timing target is asserted), and the
// robot state machine standing up and sitting down on the MuJoCo plant
// without the feet sliding.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "config_fixtures.hpp"
#include "leggo/diagnostics/percentile.hpp"
#include "leggo/runtime/command_arbiter.hpp"
#include "leggo/runtime/command_guard.hpp"
#include "leggo/runtime/health_diagnostics.hpp"
#include "leggo/runtime/periodic_loop.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace leggo::runtime {
namespace {

TEST(CommandGuard, RejectsNonFiniteClampsExcessAndStopsWhenCommandsStop) {
  CommandGuard g({1.0, 1.0, 0.5});
  EXPECT_EQ(g.current(0.0).vx, 0.0);  // nothing yet: stand
  EXPECT_TRUE(g.submit({0.3, 0.0, 0.1}, 0.0));
  EXPECT_DOUBLE_EQ(g.current(0.1).vx, 0.3);
  EXPECT_FALSE(g.submit({std::nan(""), 0.0, 0.0}, 0.2));
  EXPECT_FALSE(g.submit({0.0, INFINITY, 0.0}, 0.2));
  EXPECT_DOUBLE_EQ(g.current(0.2).vx, 0.3);  // the last valid one stands
  EXPECT_TRUE(g.submit({3.0, 4.0, -5.0}, 0.3));
  const auto t = g.current(0.3);
  EXPECT_NEAR(std::hypot(t.vx, t.vy), 1.0, 1e-12);
  EXPECT_NEAR(t.vx / t.vy, 0.75, 1e-12);  // direction kept
  EXPECT_DOUBLE_EQ(t.wz, -1.0);
  EXPECT_EQ(g.counters().rejected, 2u);
  EXPECT_EQ(g.counters().clamped, 1u);
  EXPECT_EQ(g.counters().accepted, 2u);
  // Silence for longer than the timeout: zero, counted once.
  EXPECT_EQ(g.current(0.81).vx, 0.0);
  EXPECT_EQ(g.current(0.9).vx, 0.0);
  EXPECT_EQ(g.counters().timeouts, 1u);
  EXPECT_TRUE(g.timedOut());
  g.submit({0.2, 0.0, 0.0}, 1.0);
  EXPECT_DOUBLE_EQ(g.current(1.0).vx, 0.2);
}

// vx = 1e308 used to walk the robot at its top speed (clamped); a value
// beyond ten times the limit is no command anyone meant: rejected like NaN,
// and the last valid twist stands. Up to ten times it is clamped as before.
TEST(CommandGuard, ATwistBeyondTenTimesItsLimitIsRejectedNotClamped) {
  const CommandLimits limits{1.0, 0.5, 0.5};
  CommandGuard g(limits);
  ASSERT_TRUE(g.submit({0.3, 0.0, 0.1}, 0.0));
  for (const trajectory::Twist& t : std::vector<trajectory::Twist>{
           {1e308, 0.0, 0.0}, {0.0, -1e308, 0.0}, {0.0, 0.0, 1e308}, {7.1, 7.1, 0.0}, {0.0, 0.0, -5.01}}) {
    EXPECT_TRUE(isAbsurdCommand(t, limits)) << t.vx << " " << t.vy << " " << t.wz;
    EXPECT_FALSE(g.submit(t, 0.1));
  }
  EXPECT_EQ(g.counters().rejected, 5u);
  EXPECT_EQ(g.counters().clamped, 0u);
  EXPECT_DOUBLE_EQ(g.current(0.1).vx, 0.3);  // the last valid one stands
  EXPECT_DOUBLE_EQ(g.current(0.1).wz, 0.1);
  // At ten times the limit (not beyond): clamped to the limit.
  EXPECT_FALSE(isAbsurdCommand({6.0, 8.0, -5.0}, limits));
  EXPECT_TRUE(g.submit({6.0, 8.0, -5.0}, 0.2));
  EXPECT_NEAR(std::hypot(g.current(0.2).vx, g.current(0.2).vy), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.current(0.2).wz, -0.5);
  EXPECT_EQ(g.counters().clamped, 1u);
}

// The one percentile rule (nearest rank, index round(p·(n − 1))) on values
// whose ranks are known, in any order.
TEST(Percentile, NearestRankOnTheSortedValues) {
  std::vector<double> v;
  for (int k = 101; k >= 1; --k) v.push_back(k);  // 1..101, reversed
  EXPECT_EQ(diagnostics::percentile(v, 0.0), 1.0);
  EXPECT_EQ(diagnostics::percentile(v, 0.5), 51.0);
  EXPECT_EQ(diagnostics::percentile(v, 0.99), 100.0);
  EXPECT_EQ(diagnostics::percentile(v, 1.0), 101.0);
  EXPECT_EQ(diagnostics::percentile({4, 1, 3, 2}, 0.5), 3.0);  // the upper of two middles: round(1.5) = 2
  EXPECT_EQ(diagnostics::percentile({}, 0.5), 0.0);
}

TEST(PeriodicLoop, KeepsAbsoluteDeadlinesAndCountsOverruns) {
  PeriodicLoop loop(0.002, 1000);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 100; ++k) loop.wait();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed, 0.199);  // never faster than the deadlines
  EXPECT_EQ(loop.statistics().periods, 100u);
  // Counted from here: on a loaded machine the waits above may overrun too.
  const auto before = loop.statistics();
  for (int k = 0; k < 20; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // work longer than the period
    loop.wait();
  }
  const auto after = loop.statistics();
  EXPECT_GE(after.overruns - before.overruns, 19u);
  // Each 5 ms of work on a 2 ms period passes over at least two deadlines.
  EXPECT_GE(after.skipped_periods - before.skipped_periods, 2 * (after.overruns - before.overruns));
  // The jitter figures are ordered percentiles of the same wake-ups.
  EXPECT_GE(after.jitter_p99_us, after.jitter_p50_us);
  EXPECT_GE(after.jitter_max_us, after.jitter_p99_us);
  EXPECT_GT(after.jitter_max_us, 0.0);  // a real clock never wakes exactly on time
}

TEST(PeriodicLoop, RunLateRunsAMissedPeriodAtOnceAndSkipsOnlyWholePeriodsBeyond) {
  // Long periods, so that a loaded machine's scheduling (a few ms) cannot
  // pass for the loop's own sleeping or skipping.
  PeriodicLoop loop(0.050, 100, OverrunPolicy::RunLate);
  loop.wait();
  // 60 ms of work on a 50 ms period: the next period is 10 ms late and runs
  // at once (a Skip loop would sleep 40 ms to the deadline after).
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  const auto t0 = std::chrono::steady_clock::now();
  const double late = loop.wait();
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(late, 0.0);
  // A Skip loop would sleep 40 ms here; 35 ms leaves room for a loaded
  // machine's scheduling and still tells the two apart.
  EXPECT_LT(waited, 0.035) << "a late period must not sleep";
  EXPECT_EQ(loop.statistics().overruns, 1u);
  EXPECT_EQ(loop.statistics().skipped_periods, 0u);
  // 170 ms on: about 120 ms behind the next deadline, so two whole periods
  // are passed over and the late one runs.
  std::this_thread::sleep_for(std::chrono::milliseconds(170));
  const double late2 = loop.wait();
  EXPECT_LT(late2, 0.050) << "never more than a period behind after a wait";
  EXPECT_GE(loop.statistics().skipped_periods, 2u);
  EXPECT_LE(loop.statistics().skipped_periods, 3u);
}

TEST(CommandArbiter, FirstWriterOwnsUntilSilentThenHandsOver) {
  CommandArbiter a(0.5);
  const WriterId one{1}, two{2};
  EXPECT_TRUE(a.offer(one, 0.0));
  EXPECT_FALSE(a.offer(two, 0.1));
  EXPECT_TRUE(a.offer(one, 0.4));
  EXPECT_FALSE(a.offer(two, 0.85));  // one spoke 0.45 s ago
  EXPECT_TRUE(a.offer(two, 0.95));   // 0.55 s of silence: two takes over
  EXPECT_FALSE(a.offer(one, 1.0));
  EXPECT_EQ(a.counters().accepted, 3u);
  EXPECT_EQ(a.counters().other_writer, 3u);
  EXPECT_EQ(a.counters().handovers, 1u);
  EXPECT_EQ(a.counters().writers_seen, 2u);
}

// The state machine as shipped (config/controller.yaml's runtime section).
StateMachineParams shippedMachine() { return test::controllerConfig().runtime.machine; }

struct Rig {
  control::Controller controller{test::bruce(), test::controllerConfig(), test::gaitTable(), "tripod"};
  sim::Simulator sim{test::bruce(), sim::TerrainSpec{}, test::simOptions()};
  RobotStateMachine machine{controller, test::bruce(), shippedMachine()};
  plant::JointCommand cmd;
  void run(double seconds, const trajectory::Twist& twist = {}) {
    const int n = static_cast<int>(std::lround(seconds / controller.period()));
    for (int k = 0; k < n; ++k) {
      machine.tick(sim.sense(), twist, cmd);
      sim.step(cmd);
    }
  }
  Eigen::Vector2d footWorld(int i) const {
    const auto g = sim.truth();
    return (g.position + g.orientation * g.tip[static_cast<std::size_t>(i)]).head<2>();
  }
};

TEST(RobotStateMachine, StandsUpWalksAndSitsDownWithoutSlidingItsFeet) {
  Rig rig;
  rig.sim.reset(rig.machine.sittingPosture());
  const double sit = rig.sim.truth().position.z();
  EXPECT_NEAR(sit, shippedMachine().sit_height, 0.01);
  std::array<Eigen::Vector2d, 6> feet;
  for (int i = 0; i < 6; ++i) feet[static_cast<std::size_t>(i)] = rig.footWorld(i);

  rig.machine.requestStand();
  EXPECT_EQ(rig.machine.state(), RobotState::StandingUp);
  rig.run(shippedMachine().transition_time + 1.0);
  EXPECT_EQ(rig.machine.state(), RobotState::Standing);
  EXPECT_NEAR(rig.sim.truth().position.z(), test::bruce().stance_height, 0.015);
  for (int i = 0; i < 6; ++i) EXPECT_LT((rig.footWorld(i) - feet[static_cast<std::size_t>(i)]).norm(), 0.005) << i;

  rig.run(2.0, {0.3, 0.0, 0.0});
  EXPECT_EQ(rig.machine.state(), RobotState::Walking);
  rig.run(4.0);
  EXPECT_EQ(rig.machine.state(), RobotState::Standing);

  for (int i = 0; i < 6; ++i) feet[static_cast<std::size_t>(i)] = rig.footWorld(i);
  rig.machine.requestSit();
  EXPECT_EQ(rig.machine.state(), RobotState::SittingDown);
  rig.run(shippedMachine().transition_time + 0.005);
  EXPECT_EQ(rig.machine.state(), RobotState::Idle);
  EXPECT_NEAR(rig.sim.truth().position.z(), shippedMachine().sit_height, 0.015);
  for (int i = 0; i < 6; ++i) EXPECT_LT((rig.footWorld(i) - feet[static_cast<std::size_t>(i)]).norm(), 0.005) << i;
}

// A leg fails while walking (its tibia linkage breaks, the controller not
// told): the machine turns Degraded once the controller has parked it, walks
// on, refuses to sit on five legs, and an EStop and reset still work.
TEST(RobotStateMachine, ABrokenLegWhileWalkingTurnsItDegraded) {
  Rig rig;
  rig.sim.reset(rig.machine.sittingPosture());
  rig.machine.requestStand();
  rig.run(shippedMachine().transition_time + 0.2);
  ASSERT_EQ(rig.machine.state(), RobotState::Standing);
  sim::Fault broken;  // two seconds into the walk
  broken.type = sim::FaultType::BrokenLinkage;
  broken.t = rig.sim.time() + 2.0;
  broken.leg = 2;
  broken.joint = 2;
  rig.sim.setFaults({broken});
  rig.run(2.0, {0.3, 0.0, 0.0});
  EXPECT_EQ(rig.machine.state(), RobotState::Walking);
  rig.run(1.5, {0.3, 0.0, 0.0});
  EXPECT_EQ(rig.machine.state(), RobotState::Degraded);
  EXPECT_EQ(rig.controller.parkedLeg(), 2);
  // What rt/diagnostics says: the injected leg failed and parked, the rest
  // healthy, the robot degraded.
  const HealthSnapshot snap{&rig.controller.health(), rig.controller.parkedLeg(), rig.machine.state(), "",
                            rig.sim.time(), "bruce"};
  const ros::DiagnosticArray diag = healthDiagnostics(snap);
  ASSERT_EQ(diag.status.size(), 8u);  // robot, six legs, IMU
  EXPECT_EQ(diag.status[0].level, ros::DiagnosticStatus::kWarn);
  for (int leg = 0; leg < 6; ++leg) {
    const ros::DiagnosticStatus& d = diag.status[static_cast<std::size_t>(1 + leg)];
    EXPECT_EQ(d.hardware_id, model::kLegNames[static_cast<std::size_t>(leg)]);
    EXPECT_EQ(d.level, leg == 2 ? ros::DiagnosticStatus::kError : ros::DiagnosticStatus::kOk) << d.name << ": " << d.message;
  }
  EXPECT_NE(diag.status[3].message.find("parked"), std::string::npos) << diag.status[3].message;
  EXPECT_EQ(diag.status[7].level, ros::DiagnosticStatus::kOk);
  const double x = rig.sim.truth().position.x();
  rig.run(3.0, {0.3, 0.0, 0.0});
  EXPECT_GT(rig.sim.truth().position.x() - x, 0.5) << "it should walk on";
  rig.machine.requestSit();
  EXPECT_EQ(rig.machine.state(), RobotState::Degraded);
  rig.machine.estop("test");
  rig.machine.reset();
  EXPECT_EQ(rig.machine.state(), RobotState::Idle);
}

// A driver died: serve published one ERROR and then nothing (its 1 Hz
// schedule ran on the plant's time, which stood still), and went on calling
// the IMU "samples arriving". Now the schedule runs on the caller's clock and
// repeats an unchanged ERROR once a second; the sensors' statuses are STALE.
TEST(HealthDiagnostics, WhileThePlantIsSilentTheSensorsAreStaleAndTheErrorRepeats) {
  control::LegHealthData health;
  health.legs[2].failed = true;
  health.legs[2].joint = 2;
  HealthSnapshot snap{&health, -1, RobotState::EStop, "driver silent: no joint state", 12.5, "bruce", 2.25};
  const ros::DiagnosticArray diag = healthDiagnostics(snap);
  ASSERT_EQ(diag.status.size(), 8u);
  EXPECT_EQ(diag.status[0].level, ros::DiagnosticStatus::kError);  // the robot: e-stop, with why
  EXPECT_NE(diag.status[0].message.find("driver silent"), std::string::npos);
  for (std::size_t k = 1; k < 8; ++k) {
    EXPECT_EQ(diag.status[k].level, ros::DiagnosticStatus::kStale) << diag.status[k].name;
    EXPECT_NE(diag.status[k].message.find("no state from the plant for 2.250 s"), std::string::npos)
        << diag.status[k].message;
  }
  EXPECT_NE(diag.status[3].message.find("last known: failed"), std::string::npos) << diag.status[3].message;
  EXPECT_EQ(diag.status[7].name, "leggo: imu");
  // Back: the sensors' own judgement again, and the signature says it changed.
  const std::string stale_signature = healthSignature(snap);
  snap.plant_silent_for = -1.0;
  EXPECT_NE(healthSignature(snap), stale_signature);
  EXPECT_EQ(healthDiagnostics(snap).status[7].level, ros::DiagnosticStatus::kOk);
  EXPECT_EQ(healthDiagnostics(snap).status[3].level, ros::DiagnosticStatus::kError);

  // The schedule: five seconds of calls at 100 Hz with one unchanged
  // signature publish at 0, 1, 2, 3 and 4 s; a change publishes at once.
  DiagnosticsSchedule schedule(1.0);
  std::vector<double> published;
  for (int k = 0; k < 500; ++k) {
    const double now = 0.01 * k;
    if (schedule.due(now, stale_signature)) published.push_back(now);
  }
  ASSERT_EQ(published.size(), 5u);
  for (std::size_t i = 0; i < published.size(); ++i) EXPECT_NEAR(published[i], static_cast<double>(i), 0.011);
  EXPECT_FALSE(schedule.due(4.995, stale_signature));
  EXPECT_TRUE(schedule.due(4.995, "changed"));
}

TEST(RobotStateMachine, EStopDampsTheJointsAndATiltStopsTheRobot) {
  Rig rig;
  plant::PlantState s;
  s.q = rig.controller.standingPosture();
  s.qd.setConstant(0.4);
  rig.machine.requestStand();
  rig.machine.estop("test");
  plant::JointCommand cmd;
  rig.machine.tick(s, {}, cmd);
  EXPECT_EQ(rig.machine.state(), RobotState::EStop);
  for (int j = 0; j < 18; ++j) EXPECT_DOUBLE_EQ(cmd.tau[j], -shippedMachine().estop_damping * 0.4);
  rig.machine.reset();
  EXPECT_EQ(rig.machine.state(), RobotState::Idle);
  // Tipped over while standing up: a safe stop, with the reason.
  rig.machine.requestStand();
  s.imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  rig.machine.tick(s, {}, cmd);
  EXPECT_EQ(rig.machine.state(), RobotState::EStop);
  EXPECT_NE(std::string(rig.machine.stopReason()).find("tilt"), std::string::npos);
}

}  // namespace
}  // namespace leggo::runtime
