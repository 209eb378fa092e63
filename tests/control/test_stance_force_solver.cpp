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
  // the body; the solver's split has zero moment (DESIGN.md: the heart of it).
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

}  // namespace
}  // namespace leggo::control
