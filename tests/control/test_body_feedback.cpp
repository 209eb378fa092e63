// The closed loop's body wrench against hand-derived cases, and the stance
// force solver meeting a requested body force and moment (summed back from
// its foot forces).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/body_feedback.hpp"
#include "leggo/control/stance_force_solver.hpp"

namespace leggo::control {
namespace {

BodyFeedbackParams gains() {
  BodyFeedbackParams p;
  p.height_stiffness = 2000.0;
  p.height_damping = 300.0;
  p.velocity_gain = 300.0;
  p.attitude_stiffness = 300.0;
  p.attitude_damping = 30.0;
  p.yaw_rate_gain = 30.0;
  return p;
}

// Straight up in the level frame: the posed normal that holds the body level.
const Eigen::Vector3d kLevel = Eigen::Vector3d::UnitZ();

TEST(BodyFeedback, NothingToCorrectAsksNothing) {
  BodyEstimate e;
  e.velocity = Eigen::Vector3d(0.5, 0.0, 0.0);
  const BodyWrench w = bodyFeedback(gains(), e, 0.39, 0.39, {0.5, 0.0, 0.0}, kLevel);
  EXPECT_LT(w.force.norm(), 1e-12);
  EXPECT_LT(w.moment.norm(), 1e-12);
  EXPECT_LT((w.gravity - Eigen::Vector3d(0, 0, -model::kGravity)).norm(), 1e-12);
}

TEST(BodyFeedback, ARolledBodyIsRightedAndFeelsGravityTilted) {
  BodyEstimate e;
  const double roll = 0.1;
  e.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  e.angular_velocity = Eigen::Vector3d(0.2, -0.1, 0.0);
  const BodyWrench w = bodyFeedback(gains(), e, 0.39, 0.39, {}, kLevel);
  // Rolled right-side up by +0.1 rad about x: the moment about x is −Ka sin(roll) − Da ω_x.
  EXPECT_NEAR(w.moment.x(), -300.0 * std::sin(roll) - 30.0 * 0.2, 1e-9);
  EXPECT_NEAR(w.moment.y(), 30.0 * 0.1, 1e-9);
  EXPECT_NEAR(w.moment.z(), 0.0, 1e-12);
  // Gravity in the body frame: g (0, −sin, −cos) for a roll about x.
  EXPECT_LT((w.gravity - model::kGravity * Eigen::Vector3d(0.0, -std::sin(roll), -std::cos(roll))).norm(), 1e-12);
}

// Walk-plane posing, hand-derived: a 10° slope rising along +x has the
// normal (−sin 10°, 0, cos 10°). A level body asked to pose to it is pitched
// nose up (a negative moment about y, −Ka sin 10°); a body already pitched
// nose up by 10° is asked nothing, while holding it level would pitch it
// back down by the same moment. (No heading here: the level frame is the world's.)
// Turned to face +y, the same slope rising along the body's x asks the same.
TEST(BodyFeedback, PosesToTheWalkPlaneNormalItIsGiven) {
  const double slope = 10.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d normal(-std::sin(slope), 0.0, std::cos(slope));  // level frame
  BodyEstimate level;
  const BodyWrench w = bodyFeedback(gains(), level, 0.39, 0.39, {}, normal);
  EXPECT_NEAR(w.moment.y(), -300.0 * std::sin(slope), 1e-9);
  EXPECT_NEAR(w.moment.x(), 0.0, 1e-12);
  BodyEstimate posed;
  posed.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitY()));  // nose up
  EXPECT_LT(bodyFeedback(gains(), posed, 0.39, 0.39, {}, normal).moment.norm(), 1e-9);
  EXPECT_NEAR(bodyFeedback(gains(), posed, 0.39, 0.39, {}, kLevel).moment.y(), 300.0 * std::sin(slope), 1e-9);
  BodyEstimate turned;
  turned.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()));
  const BodyWrench t = bodyFeedback(gains(), turned, 0.39, 0.39, {}, normal);
  EXPECT_NEAR(t.moment.y(), -300.0 * std::sin(slope), 1e-9);
  EXPECT_NEAR(t.moment.x(), 0.0, 1e-12);
}

TEST(BodyFeedback, HeightSpeedAndYawRateErrorsAlongTheEstimatedHeading) {
  BodyEstimate e;
  // Facing world +y; walking 0.4 m/s of a commanded 0.5 m/s forward, sinking at 0.1 m/s, 2 cm low.
  e.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()));
  e.velocity = Eigen::Vector3d(0.0, 0.4, -0.1);
  e.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
  const BodyWrench w = bodyFeedback(gains(), e, 0.37, 0.39, {0.5, 0.0, 0.2}, kLevel);
  EXPECT_NEAR(w.force.x(), 300.0 * 0.1, 1e-9);                  // forward, body frame
  EXPECT_NEAR(w.force.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.force.z(), 2000.0 * 0.02 + 300.0 * 0.1, 1e-9);  // up
  EXPECT_NEAR(w.moment.z(), 30.0 * (0.2 - 0.1), 1e-9);
}

TEST(StanceForceSolver, MeetsARequestedBodyForceAndMoment) {
  const auto& robot = test::bruce();
  StanceForceInput in;
  for (std::size_t i = 0; i < 6; ++i) {
    in.foot[i] = robot.legs[i].nominal_foothold;
    in.weight[i] = 1.0;
  }
  in.com = robot.body.com;
  in.mass = robot.totalMass();
  in.force = Eigen::Vector3d(20.0, -15.0, 30.0);
  in.moment = Eigen::Vector3d(6.0, -4.0, 3.0);
  const StanceForces out = solveStanceForces(in, test::controllerConfig().tip.solver);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 6; ++i) {
    force += out.force[i];
    moment += (in.foot[i] - in.com).cross(out.force[i]);
  }
  EXPECT_EQ(out.status, StanceStatus::Balanced);
  EXPECT_LT((force - (in.mass * Eigen::Vector3d(0, 0, model::kGravity) + in.force)).norm(), 1e-2);
  EXPECT_LT((moment - in.moment).norm(), 1e-2);
}

}  // namespace
}  // namespace leggo::control
