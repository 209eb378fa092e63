// Leg kinematics against itself only where the check is independent of the
// code under test: IK∘FK round trips, finite differences of FK, brute-force
// search for the nearest feasible point, and a counting allocator.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "leggo/diagnostics/alloc_counter.hpp"
#include "bruce.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace leggo::model {
namespace {

using test::bruce;

JointVector randomInLimits(const LegModel& leg, std::mt19937_64& rng) {
  JointVector q;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const auto& lim = leg.joints[static_cast<std::size_t>(k)];
    q[k] = std::uniform_real_distribution<double>(lim.min, lim.max)(rng);
  }
  return q;
}

TEST(LegKinematics, NominalStanceMatchesTheDescription) {
  // Femur level and tibia vertical put the foot l1 + l2 out and l3 down.
  const LegModel& leg = bruce().leg(LegId::ML);
  const Eigen::Vector3d tip = tipInLegFrame(leg, {0.0, 0.0, M_PI / 2});
  EXPECT_NEAR(tip.x(), leg.links.coxa + leg.links.femur, 1e-12);
  EXPECT_NEAR(tip.y(), 0.0, 1e-12);
  EXPECT_NEAR(tip.z(), -leg.links.tibia, 1e-12);
  // Left legs point +y, right legs -y in the body frame at q1 = 0.
  EXPECT_GT(tipPosition(bruce().leg(LegId::FL), {0, 0, M_PI / 2}).y(), 0.5);
  EXPECT_LT(tipPosition(bruce().leg(LegId::RR), {0, 0, M_PI / 2}).y(), -0.5);
}

TEST(LegKinematics, InverseOfForwardRoundTripsOnEveryLeg) {
  std::mt19937_64 rng(42);
  int checked = 0;
  for (const LegModel& leg : bruce().legs) {
    for (int n = 0; n < 5000; ++n) {
      const JointVector q = randomInLimits(leg, rng);
      const Eigen::Vector3d target = tipPosition(leg, q);
      const IkResult ik = inverseKinematics(leg, target);
      ASSERT_EQ(ik.status, IkStatus::Ok) << "q = " << q.transpose();
      ASSERT_LT((tipPosition(leg, ik.q) - target).norm(), 1e-9) << "q = " << q.transpose();
      ASSERT_TRUE(withinLimits(leg, ik.q));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30000);
}

TEST(LegKinematics, InverseRecoversTheKneeUpBranchAwayFromSingularities) {
  std::mt19937_64 rng(7);
  const LegModel& leg = bruce().leg(LegId::MR);
  for (int n = 0; n < 2000; ++n) {
    const JointVector q = randomInLimits(leg, rng);
    const Eigen::Matrix3d j = tipJacobian(leg, q);
    if (std::abs(j.determinant()) < 1e-4) continue;  // joint values ill-defined there
    const IkResult ik = inverseKinematics(leg, tipPosition(leg, q));
    ASSERT_LT((ik.q - q).norm(), 1e-6) << "q = " << q.transpose();
  }
}

TEST(LegKinematics, JacobianMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(3);
  constexpr double h = 1e-6;
  for (const LegModel& leg : bruce().legs) {
    for (int n = 0; n < 500; ++n) {
      const JointVector q = randomInLimits(leg, rng);
      const Eigen::Matrix3d j = tipJacobian(leg, q);
      for (int k = 0; k < 3; ++k) {
        JointVector qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        const Eigen::Vector3d fd = (tipPosition(leg, qp) - tipPosition(leg, qm)) / (2 * h);
        ASSERT_LT((fd - j.col(k)).norm(), 1e-8) << "joint " << k << " q = " << q.transpose();
      }
    }
  }
}

TEST(LegKinematics, JointVelocitiesReproduceTheTipVelocity) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> v(-2.0, 2.0);
  const LegModel& leg = bruce().leg(LegId::FL);
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = randomInLimits(leg, rng);
    const Eigen::Vector3d tip_v(v(rng), v(rng), v(rng));
    JointVector qd;
    if (jointVelocities(leg, q, tip_v, qd) != VelocityStatus::Ok) continue;
    // Independent of the solver: move the joints by qd·dt and difference FK.
    constexpr double dt = 1e-7;
    const Eigen::Vector3d moved = (tipPosition(leg, q + qd * dt) - tipPosition(leg, q)) / dt;
    ASSERT_LT((moved - tip_v).norm(), 1e-4 * (1.0 + tip_v.norm()));
  }
}

TEST(LegKinematics, UnreachableTargetGivesNearestReachablePointAndStatus) {
  const LegModel& leg = bruce().leg(LegId::ML);
  const Eigen::Vector3d far = leg.pivot + Eigen::Vector3d(0.0, 3.0, -0.3);
  const IkResult ik = inverseKinematics(leg, far);
  EXPECT_EQ(ik.status, IkStatus::OutOfReach);
  EXPECT_TRUE(ik.q.allFinite());
  EXPECT_TRUE(withinLimits(leg, ik.q));
  EXPECT_NEAR(ik.error, (tipPosition(leg, ik.q) - far).norm(), 1e-12);
}

// Brute force over the joint box: nothing inside the limits is meaningfully
// closer than what IK returned.
double bruteForceNearest(const LegModel& leg, const Eigen::Vector3d& target) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int n = 60;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c) {
        const auto& j = leg.joints;
        const JointVector q(j[0].min + (j[0].max - j[0].min) * a / n,
                            j[1].min + (j[1].max - j[1].min) * b / n,
                            j[2].min + (j[2].max - j[2].min) * c / n);
        best = std::min(best, (tipPosition(leg, q) - target).norm());
      }
  return best;
}

TEST(LegKinematics, TargetOutsideJointLimitsGivesNearestFeasiblePoint) {
  const LegModel& leg = bruce().leg(LegId::ML);
  const std::array<Eigen::Vector3d, 4> targets = {
      leg.pivot + Eigen::Vector3d(0.45, 0.1, -0.35),   // beyond the coxa limit
      leg.pivot + Eigen::Vector3d(0.0, 0.15, -0.1),    // folded tighter than the knee allows
      leg.pivot + Eigen::Vector3d(0.0, 0.2, 0.45),     // above the femur's reach
      leg.pivot + Eigen::Vector3d(-0.2, -0.1, -0.3)};  // behind the body side
  for (const auto& target : targets) {
    const IkResult ik = inverseKinematics(leg, target);
    EXPECT_NE(ik.status, IkStatus::Ok);
    EXPECT_TRUE(withinLimits(leg, ik.q));
    // The grid step is ~1.5 cm of tip travel; IK must be at least as good.
    EXPECT_LE(ik.error, bruteForceNearest(leg, target) + 1e-9) << target.transpose();
  }
}

TEST(LegKinematics, NonFiniteInputNeverGivesNaN) {
  const LegModel& leg = bruce().leg(LegId::RR);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& bad : {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, inf, 0)}) {
    const IkResult ik = inverseKinematics(leg, bad);
    EXPECT_EQ(ik.status, IkStatus::InvalidTarget);
    EXPECT_TRUE(ik.q.allFinite());
    EXPECT_TRUE(withinLimits(leg, ik.q));
    JointVector qd;
    EXPECT_EQ(jointVelocities(leg, ik.q, bad, qd), VelocityStatus::Invalid);
    EXPECT_TRUE(qd.allFinite());
  }
  // Straight leg (knee singular): damped, finite.
  JointVector qd;
  const JointVector straight(0.0, 0.0, 0.0);
  EXPECT_EQ(jointVelocities(leg, straight, {0.0, 0.0, 1.0}, qd), VelocityStatus::NearSingular);
  EXPECT_TRUE(qd.allFinite());
}

TEST(LegKinematics, PerTickCallsAllocateNothing) {
  const auto& robot = bruce();
  std::mt19937_64 rng(5);
  std::vector<JointVector> configs;
  for (int n = 0; n < 200; ++n) configs.push_back(randomInLimits(robot.legs[0], rng));
  double sink = 0.0;
  const diagnostics::AllocationCounter counter;
  for (const JointVector& q : configs) {
    for (const LegModel& leg : robot.legs) {
      const Eigen::Vector3d tip = tipPosition(leg, q);
      const Eigen::Matrix3d j = tipJacobian(leg, q);
      const IkResult exact = inverseKinematics(leg, tip);
      const IkResult limited = inverseKinematics(leg, tip + Eigen::Vector3d(0.5, 0.5, 0.5));
      JointVector qd;
      jointVelocities(leg, q, Eigen::Vector3d(0.5, -0.1, 0.2), qd);
      sink += j(0, 0) + exact.q[0] + limited.q[1] + qd[2];
    }
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace leggo::model

namespace leggo::diagnostics {
namespace {
// The allocation test above means something only if the counter sees allocations.
TEST(AllocationCounter, SeesAHeapAllocation) {
  const AllocationCounter counter;
  auto* volatile p = new int(3);
  delete p;
  EXPECT_EQ(counter.count(), 1u);
}

// The per-thread counter sees this thread's allocations and not another's
// (the other thread is started before counting: starting it allocates here).
TEST(AllocationCounter, TheThreadCounterSeesOnlyItsThread) {
  std::atomic<int> stage{0};
  std::thread other([&stage] {
    while (stage.load() != 1) std::this_thread::yield();
    auto* volatile p = new int(4);
    delete p;
    stage.store(2);
  });
  const ThreadAllocationCounter mine;
  const AllocationCounter all;
  stage.store(1);
  while (stage.load() != 2) std::this_thread::yield();
  EXPECT_EQ(mine.count(), 0u);
  EXPECT_EQ(all.count(), 1u);
  auto* volatile q = new int(5);
  delete q;
  EXPECT_EQ(mine.count(), 1u);
  other.join();
}
}  // namespace
}  // namespace leggo::diagnostics
