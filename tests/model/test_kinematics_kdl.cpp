// Forward kinematics and the tip Jacobian against orocos-KDL chains built
// from the same robot description (control::legChain, the chain of the KDL
// inverse dynamics the controller's own is held to): an independent
// implementation of the same geometry (KDL composes frames and joint
// twists; leggo uses closed-form expressions).
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "bruce.hpp"
#include "leggo/control/kdl_leg_dynamics.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace leggo::model {
namespace {

TEST(KinematicsVsKdl, ForwardKinematicsAndJacobianAgreeOnEveryLeg) {
  std::mt19937_64 rng(2024);
  int checked = 0;
  for (const LegModel& leg : test::bruce().legs) {
    const KDL::Chain chain = control::legChain(leg);
    ASSERT_EQ(chain.getNrOfJoints(), 3u);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    for (int n = 0; n < 2000; ++n) {
      JointVector q;
      KDL::JntArray kq(3);
      for (unsigned k = 0; k < 3; ++k) {
        const auto& lim = leg.joints[k];
        q[k] = std::uniform_real_distribution<double>(lim.min, lim.max)(rng);
        kq(k) = q[k];
      }
      KDL::Frame tip;
      ASSERT_GE(fk.JntToCart(kq, tip), 0);
      const Eigen::Vector3d ours = tipPosition(leg, q);
      ASSERT_NEAR(ours.x(), tip.p.x(), 1e-12);
      ASSERT_NEAR(ours.y(), tip.p.y(), 1e-12);
      ASSERT_NEAR(ours.z(), tip.p.z(), 1e-12);

      KDL::Jacobian kj(3);
      ASSERT_GE(jac.JntToJac(kq, kj), 0);
      const Eigen::Matrix3d j = tipJacobian(leg, q);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) ASSERT_NEAR(j(r, c), kj(r, c), 1e-12);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12000);
}

}  // namespace
}  // namespace leggo::model
