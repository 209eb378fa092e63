// The stance force solver checked by summing forces and moments here, not
// by the solver's own residuals.
#include <gtest/gtest.h>

#include <random>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/stance_force_solver.hpp"

namespace leggo::control {
namespace {

// The solver as shipped (config/controller.yaml's tip_controller.solver).
const StanceForceParams& shipped() { return test::controllerConfig().tip.solver; }

struct Totals {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

Totals sumUp(const StanceForceInput& in, const StanceForces& out) {
  Totals t;
  for (std::size_t i = 0; i < 6; ++i) {
    t.force += out.force[i];
    const Eigen::Vector3d lever = in.foot[i] - in.com;
    t.moment += Eigen::Vector3d(lever.y() * out.force[i].z() - lever.z() * out.force[i].y(),
                                lever.z() * out.force[i].x() - lever.x() * out.force[i].z(),
                                lever.x() * out.force[i].y() - lever.y() * out.force[i].x());
  }
  return t;
}

StanceForceInput bruceStance(std::mt19937_64& rng) {
  const auto& robot = test::bruce();
  StanceForceInput in;
  std::uniform_real_distribution<double> jitter(-0.12, 0.12);
  for (std::size_t i = 0; i < 6; ++i) {
    in.foot[i] = robot.legs[i].nominal_foothold + Eigen::Vector3d(jitter(rng), 0.3 * jitter(rng), 0.1 * jitter(rng));
  }
  in.com = robot.body.com;
  in.mass = robot.totalMass();
  return in;
}

TEST(StanceForceSolver, ThreeToSixFeetCarryTheWeightWithZeroMomentAboutTheCom) {
  std::mt19937_64 rng(4);
  const std::vector<std::vector<int>> stances = {
      {0, 4, 2}, {3, 1, 5},              // the two tripods
      {0, 5, 1, 4}, {0, 2, 3, 5},        // four feet
      {0, 1, 2, 3, 4}, {1, 2, 3, 4, 5},  // five
      {0, 1, 2, 3, 4, 5}};               // all six
  int checked = 0;
  for (const auto& legs : stances) {
    for (int n = 0; n < 200; ++n) {
      StanceForceInput in = bruceStance(rng);
      for (int i : legs) in.weight[static_cast<std::size_t>(i)] = 1.0;
      if (n % 2 == 1) in.acceleration = Eigen::Vector3d(0.8, -0.3, 0.0);  // a commanded acceleration
      const StanceForces out = solveStanceForces(in, shipped());
      const Totals t = sumUp(in, out);
      const Eigen::Vector3d needed = in.mass * (in.acceleration - in.gravity);
      EXPECT_LT((t.force - needed).norm(), 1e-3) << legs.size() << " feet";
      EXPECT_LT(t.moment.norm(), 1e-3) << legs.size() << " feet";
      EXPECT_LE(out.legs, static_cast<int>(legs.size()));
      EXPECT_GE(out.legs, 3);
      EXPECT_EQ(out.status, StanceStatus::Balanced) << legs.size() << " feet, n " << n << " fz "
                                                    << out.force[0].z() << " " << out.force[1].z() << " " << out.force[2].z() << " "
                                                    << out.force[3].z() << " " << out.force[4].z() << " " << out.force[5].z();
      for (std::size_t i = 0; i < 6; ++i) {
        if (in.weight[i] == 0.0) {
          EXPECT_EQ(out.force[i].norm(), 0.0);
        }
        EXPECT_GE(out.force[i].z(), 0.0);  // feet push, never pull
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 7 * 200);
}

TEST(StanceForceSolver, EqualSplitIsNotWhatItComputes) {
  // A tripod with the CoM nearer the two-foot side: equal thirds would tip
  // the body; the solver's split has zero moment (the heart of it).
  std::mt19937_64 rng(1);
  StanceForceInput in = bruceStance(rng);
  for (int i : {0, 4, 2}) in.weight[static_cast<std::size_t>(i)] = 1.0;
  const StanceForces out = solveStanceForces(in, shipped());
  const double third = in.mass * 9.81 / 3.0;
  EXPECT_GT(std::abs(out.force[4].z() - third), 10.0);  // the lone middle foot carries more
}

TEST(StanceForceSolver, TooFewFeetGiveBestEffortAndSaySo) {
  std::mt19937_64 rng(2);
  for (const std::vector<int>& legs : {std::vector<int>{1}, std::vector<int>{0, 5}}) {
    StanceForceInput in = bruceStance(rng);
    for (int i : legs) in.weight[static_cast<std::size_t>(i)] = 1.0;
    const StanceForces out = solveStanceForces(in, shipped());
    EXPECT_EQ(out.status, StanceStatus::BestEffort);
    for (const auto& f : out.force) EXPECT_TRUE(f.allFinite());
  }
  StanceForceInput none = bruceStance(rng);
  EXPECT_EQ(solveStanceForces(none, shipped()).status, StanceStatus::NoStance);
}

TEST(StanceForceSolver, CentreOfMassOutsideTheFeetNeedsPulling) {
  std::mt19937_64 rng(3);
  StanceForceInput in = bruceStance(rng);
  for (int i : {0, 1, 2}) in.weight[static_cast<std::size_t>(i)] = 1.0;  // all on the left
  in.com = Eigen::Vector3d(0.0, -0.3, 0.0);                               // CoM far right of them
  EXPECT_EQ(solveStanceForces(in, shipped()).status, StanceStatus::Unbalanceable);
}


// Grip ratio (tangential over normal force) of the worst loaded foot,
// computed here from the forces.
double worstGrip(const StanceForceInput& in, const StanceForces& out) {
  double worst = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    if (in.weight[i] <= 0.0) continue;
    const Eigen::Vector3d& f = out.force[i];
    worst = std::max(worst, f.head<2>().norm() / std::max(f.z(), 1e-9));
  }
  return worst;
}

TEST(StanceForceSolver, HorizontalForcesAreSharedByLoadWhenAFootGripsHard) {
  // A tripod with the CoM shifted towards one foot and a hard forward
  // acceleration: the plain minimum-norm split gives each foot the same
  // horizontal force, so the lightly loaded feet grip hardest. Sharing by
  // load (the branch taken above half the friction cone) lowers the worst
  // grip and still meets the wrench.
  std::mt19937_64 rng(5);
  StanceForceInput in = bruceStance(rng);
  for (int i : {0, 2, 4}) in.weight[static_cast<std::size_t>(i)] = 1.0;
  in.com = Eigen::Vector3d(0.25, 0.05, 0.0);
  in.acceleration = Eigen::Vector3d(2.0, 0.0, 0.0);
  StanceForceParams no_sharing = shipped();
  no_sharing.friction = 100.0;  // the branch is skipped below half the cone
  const StanceForces plain = solveStanceForces(in, no_sharing);
  const StanceForces shared = solveStanceForces(in, shipped());
  ASSERT_GT(worstGrip(in, plain), 0.5 * shipped().friction);  // the branch is taken
  EXPECT_LT(worstGrip(in, shared), 0.9 * worstGrip(in, plain));
  const Totals t = sumUp(in, shared);
  EXPECT_LT((t.force - in.mass * (in.acceleration - in.gravity)).norm(), 1e-3);
  EXPECT_LT(t.moment.norm(), 1e-3);
  for (int i : {0, 2, 4}) EXPECT_GT(shared.force[static_cast<std::size_t>(i)].z(), 0.0);
}

TEST(StanceForceSolver, MetButBeyondFrictionIsUnbalanceable) {
  // Six feet, an acceleration of 0.9 g sideways: every foot pushes and the
  // wrench is met, but no split keeps the feet inside the shipped friction
  // cone (0.8): the solver must not call that balanced.
  std::mt19937_64 rng(6);
  StanceForceInput in = bruceStance(rng);
  for (auto& w : in.weight) w = 1.0;
  in.acceleration = Eigen::Vector3d(0.0, 0.9 * model::kGravity, 0.0);
  const StanceForces out = solveStanceForces(in, shipped());
  const Totals t = sumUp(in, out);
  ASSERT_LT((t.force - in.mass * (in.acceleration - in.gravity)).norm(), shipped().tolerance);
  ASSERT_LT(t.moment.norm(), shipped().tolerance);
  for (const auto& f : out.force) ASSERT_GT(f.z(), 0.0);
  ASSERT_GT(worstGrip(in, out), shipped().friction);
  EXPECT_EQ(out.status, StanceStatus::Unbalanceable);
  // The same stance at rest is balanced.
  in.acceleration.setZero();
  EXPECT_EQ(solveStanceForces(in, shipped()).status, StanceStatus::Balanced);
}

}  // namespace
}  // namespace leggo::control
