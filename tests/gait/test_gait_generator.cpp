// The gait generator's timing measured from its output: stance shares,
// relative phases of legs (from their liftoff times), signal order, and the
// behaviour through frequency and gait changes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "config_fixtures.hpp"
#include "leggo/gait/gait_generator.hpp"

namespace leggo::gait {
namespace {

constexpr double kDt = 1.0 / 800.0;

struct Trace {
  std::array<std::vector<double>, model::kNumLegs> liftoffs, touchdowns;
  std::array<double, model::kNumLegs> stance_time{};
  double total = 0.0;
};

Trace run(GaitGenerator& g, double seconds, double t0 = 0.0) {
  Trace tr;
  const long n = std::lround(seconds / kDt);
  for (long k = 0; k < n; ++k) {
    g.advance(kDt);
    const double t = t0 + static_cast<double>(k + 1) * kDt;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto& leg = g.leg(i);
      const auto u = static_cast<std::size_t>(i);
      if (leg.lifted_off) tr.liftoffs[u].push_back(t - (1.0 - leg.event_fraction) * kDt);
      if (leg.touched_down) tr.touchdowns[u].push_back(t - (1.0 - leg.event_fraction) * kDt);
      if (leg.signal == Signal::Stance) tr.stance_time[u] += kDt;
    }
    tr.total += kDt;
  }
  return tr;
}

double wrap(double x) { return x - std::floor(x); }

TEST(GaitGenerator, EveryGaitHasItsDutyFactorAndPhaseOffsets) {
  for (const auto& spec : test::gaitTable().gaits) {
    SCOPED_TRACE(spec.name);
    GaitGenerator g;
    const double f = 1.25;
    g.start(spec, f);
    const Trace tr = run(g, 8.0 / f);
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto u = static_cast<std::size_t>(i);
      // Stance share over whole cycles (a first shortened swing at most costs a cycle's worth).
      EXPECT_NEAR(tr.stance_time[u] / tr.total, spec.duty_factor, 1.0 / 8.0 + 1e-3);
      // Liftoffs one period apart.
      ASSERT_GE(tr.liftoffs[u].size(), 6u);
      for (std::size_t k = 2; k < tr.liftoffs[u].size(); ++k)
        EXPECT_NEAR(tr.liftoffs[u][k] - tr.liftoffs[u][k - 1], 1.0 / f, 1e-9);
      // Touchdown (1 − β) of a period after liftoff.
      const double lift = tr.liftoffs[u][2];
      double next_td = 0;
      for (double td : tr.touchdowns[u]) if (td > lift) { next_td = td; break; }
      EXPECT_NEAR(next_td - lift, (1.0 - spec.duty_factor) / f, 1e-9);
    }
    // Relative phase of each leg against FL, from liftoff times.
    const double ref = tr.liftoffs[0][3];
    for (int i = 1; i < model::kNumLegs; ++i) {
      const auto u = static_cast<std::size_t>(i);
      double lift = 0;
      for (double t : tr.liftoffs[u]) if (t > tr.liftoffs[0][2]) { lift = t; break; }
      const double measured = wrap((lift - ref) * f);
      const double expected = wrap(spec.offset[u] - spec.offset[0]);
      EXPECT_NEAR(std::min(std::abs(measured - expected), 1.0 - std::abs(measured - expected)), 0.0, 1e-9)
          << model::kLegNames[u];
    }
  }
}

TEST(GaitGenerator, SignalsRunStanceLiftoffMidswingTouchdownWithTheirShares) {
  const auto& spec = test::gaitNamed("tripod");
  GaitGenerator g;
  g.start(spec, 1.0);
  std::vector<Signal> order;
  std::array<double, 4> time{};
  for (int k = 0; k < 800 * 4; ++k) {
    g.advance(kDt);
    const Signal s = g.leg(1).signal;  // ML
    if (order.empty() || order.back() != s) order.push_back(s);
    time[static_cast<std::size_t>(s)] += kDt;
  }
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto prev = static_cast<int>(order[k - 1]);
    EXPECT_EQ(static_cast<int>(order[k]), (prev + 1) % 4);
  }
  EXPECT_NEAR(time[0], 4 * 0.5, 2 * kDt);
  EXPECT_NEAR(time[1], 4 * 0.5 * 0.25, 2 * kDt);
  EXPECT_NEAR(time[2], 4 * 0.5 * 0.5, 2 * kDt);
  EXPECT_NEAR(time[3], 4 * 0.5 * 0.25, 2 * kDt);
}

TEST(GaitGenerator, FrequencyChangeIsARampAndPhasesStayContinuous) {
  GaitGenerator g;
  g.start(test::gaitNamed("tripod"), 1.0);
  run(g, 1.0);
  g.setFrequency(2.0, 1.0);  // 1 Hz/s
  double last_phase = g.phase(), last_f = g.frequency();
  for (int k = 0; k < 800 * 2; ++k) {
    g.advance(kDt);
    EXPECT_LE(std::abs(g.frequency() - last_f), 1.0 * kDt + 1e-12);
    EXPECT_NEAR(g.phase() - last_phase, g.frequency() * kDt, 1e-12);
    last_phase = g.phase();
    last_f = g.frequency();
  }
  EXPECT_NEAR(g.frequency(), 2.0, 1e-9);
}

TEST(GaitGenerator, GaitTransitionBlendsOffsetsWithoutReversingAnyLeg) {
  const auto& table = test::gaitTable();
  for (const char* to : {"amble", "ripple", "wave"}) {
    SCOPED_TRACE(to);
    GaitGenerator g;
    const double f = 1.0;
    g.start(test::gaitNamed(table, "tripod"), f);
    run(g, 2.0);
    g.setGait(test::gaitNamed(table, to), 1.0);
    std::array<double, model::kNumLegs> last_s{};
    std::array<bool, model::kNumLegs> was_swinging{};
    for (int k = 0; k < 800 * 2; ++k) {
      g.advance(kDt);
      for (int i = 0; i < model::kNumLegs; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const auto& leg = g.leg(i);
        const bool swinging = leg.signal != Signal::Stance;
        if (swinging && was_swinging[u] && !leg.lifted_off) {
          EXPECT_GE(leg.swing_progress, last_s[u]);
        }
        if (swinging) {
          EXPECT_GT(leg.swing_rate, 0.0);
        }
        last_s[u] = leg.swing_progress;
        was_swinging[u] = swinging;
      }
    }
    EXPECT_FALSE(g.transitioning());
    EXPECT_NEAR(g.dutyFactor(), test::gaitNamed(table, to).duty_factor, 1e-12);
    // After the blend the legs keep the new gait's relative phases.
    const Trace tr = run(g, 4.0);
    const double ref = tr.liftoffs[0][1];
    for (int i = 1; i < model::kNumLegs; ++i) {
      const auto u = static_cast<std::size_t>(i);
      double lift = 0;
      for (double t : tr.liftoffs[u]) if (t > tr.liftoffs[0][0]) { lift = t; break; }
      const double measured = wrap((lift - ref) * f);
      const double expected = wrap(test::gaitNamed(table, to).offset[u] - test::gaitNamed(table, to).offset[0]);
      const double d = std::abs(measured - expected);
      EXPECT_NEAR(std::min(d, 1.0 - d), 0.0, 1e-9) << model::kLegNames[u];
    }
  }
}

TEST(GaitGenerator, HeldLegStaysDownAndStepsAgainWhenReleased) {
  GaitGenerator g;
  g.start(test::gaitNamed("tripod"), 1.0);
  run(g, 1.0);
  g.setHold(1, true);
  const Trace held = run(g, 2.0);
  EXPECT_TRUE(held.liftoffs[1].empty());
  g.setHold(1, false);
  const Trace released = run(g, 1.0);
  EXPECT_EQ(released.liftoffs[1].size(), 1u);
}

}  // namespace
}  // namespace leggo::gait
