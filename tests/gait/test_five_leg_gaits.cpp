// The five-leg gaits (one per missing leg) against the demands,
// checked phase by phase with gait_support's exact stance sets: the missing
// leg is never needed, four of the other five are always down, each of them
// swings once a cycle; and at every phase the stance force solver carries
// Bruce's weight on the feet that are down with zero moment about the centre
// of mass, the missing leg at zero force (Balanced: the centre of mass is
// inside the support).
#include <gtest/gtest.h>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/stance_force_solver.hpp"
#include "leggo/gait/five_leg_gaits.hpp"
#include "leggo/gait/gait_support.hpp"

namespace leggo::gait {
namespace {

TEST(FiveLegGaits, FourFeetAreAlwaysDownAndTheMissingLegIsNeverNeeded) {
  const auto& robot = test::bruce();
  for (int missing = 0; missing < model::kNumLegs; ++missing) {
    SCOPED_TRACE(fiveLegGaitName(missing));
    const GaitSpec g = fiveLegGait(missing, SwingSplit{});
    std::array<double, model::kNumLegs> swing_share{};
    for (const SupportInterval& s : supportIntervals(g)) {
      control::StanceForceInput in;
      int down = 0;
      for (int i = 0; i < model::kNumLegs; ++i) {
        const auto k = static_cast<std::size_t>(i);
        in.foot[k] = robot.legs[k].nominal_foothold;
        if (i == missing) continue;
        if (s.stance[k]) {
          in.weight[k] = 1.0;
          ++down;
        } else {
          swing_share[k] += s.to - s.from;
        }
      }
      EXPECT_GE(down, 4) << "at phase " << s.from;
      in.com = robot.body.com;
      in.mass = robot.totalMass();
      const control::StanceForces out = control::solveStanceForces(in, test::controllerConfig().tip.solver);
      EXPECT_EQ(out.status, control::StanceStatus::Balanced) << "at phase " << s.from;
      Eigen::Vector3d total = Eigen::Vector3d::Zero();
      for (const auto& f : out.force) total += f;
      EXPECT_LT((total - in.mass * (in.acceleration - in.gravity)).norm(), 1e-3);
      EXPECT_EQ(out.force[static_cast<std::size_t>(missing)].norm(), 0.0);
    }
    for (int i = 0; i < model::kNumLegs; ++i) {
      if (i != missing) {
        EXPECT_NEAR(swing_share[static_cast<std::size_t>(i)], 1.0 - g.duty_factor, 1e-12) << i;
      }
    }
  }
}

TEST(FiveLegGaits, TheTableGainsOneGaitPerLegOnce) {
  const GaitTable shipped = test::gaitTable();
  const GaitTable with = withFiveLegGaits(shipped);
  ASSERT_EQ(with.gaits.size(), shipped.gaits.size() + 6);
  for (int leg = 0; leg < model::kNumLegs; ++leg) EXPECT_NE(with.find(fiveLegGaitName(leg)), nullptr);
  EXPECT_NE(with.find("five_leg_without_RL"), nullptr);
  EXPECT_EQ(withFiveLegGaits(with).gaits.size(), with.gaits.size());
}

}  // namespace
}  // namespace leggo::gait
