// The Tip Controller: impedance torques against a case derived by hand,
// saturation, and the whole controller over a simulated 10 s walk on a
// kinematic plant (the plant follows the commanded joints) — no allocation,
// no exception, finite torques within the ratings.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <vector>

#include "leggo/diagnostics/alloc_counter.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/controller.hpp"
#include "leggo/control/tip_controller.hpp"

namespace leggo::control {
namespace {

TEST(TipController, ImpedanceTorqueMatchesAHandDerivedCase) {
  // Middle-left leg, femur level, tibia vertical: q = (0, 0, π/2). In the leg
  // frame (x out along the coxa, z up) the Jacobian columns are
  //   ∂p/∂q1 = (0, l1 + l2, 0), ∂p/∂q2 = (l3, 0, l2), ∂p/∂q3 = (−l3, 0, 0).
  // The ML leg frame's x is the body's +y (mount yaw π/2), its y the body's −x.
  const auto& leg = test::bruce().leg(model::LegId::ML);
  const double l1 = leg.links.coxa, l2 = leg.links.femur, l3 = leg.links.tibia;
  const model::JointVector q(0.0, 0.0, M_PI / 2);
  const model::JointVector qd(0.2, -0.1, 0.3);
  // Leg frame Jacobian and its body-frame version, by hand.
  Eigen::Matrix3d j_leg;
  j_leg << 0.0, l3, -l3,  //
      l1 + l2, 0.0, 0.0,  //
      0.0, l2, 0.0;
  Eigen::Matrix3d leg_to_body;
  leg_to_body << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // Rz(π/2)
  const Eigen::Matrix3d j = leg_to_body * j_leg;
  const Eigen::Vector3d x = leg.pivot + leg_to_body * Eigen::Vector3d(l1 + l2, 0.0, -l3);

  trajectory::TipState desired;
  desired.position = x + Eigen::Vector3d(0.01, -0.02, 0.005);
  desired.velocity = Eigen::Vector3d(0.1, 0.0, -0.05);
  ImpedanceParams gains;
  gains.kp = Eigen::Vector3d(1000, 2000, 3000);
  gains.kv = Eigen::Vector3d(10, 20, 30);
  const Eigen::Vector3d xdot = j * qd;
  const Eigen::Vector3d f(1000 * 0.01 + 10 * (0.1 - xdot.x()), 2000 * -0.02 + 20 * (0.0 - xdot.y()),
                          3000 * 0.005 + 30 * (-0.05 - xdot.z()));
  const model::JointVector expected = j.transpose() * f;
  Eigen::Vector3d force;
  const model::JointVector tau = TipController::impedanceTorque(leg, q, qd, desired, gains, &force);
  EXPECT_LT((force - f).norm(), 1e-9);
  EXPECT_LT((tau - expected).norm(), 1e-9);
  // The numbers themselves, for the record: coxa gets only the y force times
  // the horizontal reach, femur l3·F_leg_x + l2·F_z, tibia −l3·F_leg_x.
  EXPECT_NEAR(tau[0], -(l1 + l2) * f.x(), 1e-9);
  EXPECT_NEAR(tau[1], l3 * f.y() + l2 * f.z(), 1e-9);
  EXPECT_NEAR(tau[2], -l3 * f.y(), 1e-9);
}

TEST(LegKinematics, JacobianRateMatchesFiniteDifferences) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& leg : test::bruce().legs) {
    for (int n = 0; n < 200; ++n) {
      const model::JointVector q(0.8 * u(rng), -0.2 + 0.5 * u(rng), 1.4 + 0.8 * u(rng));
      const model::JointVector qd(5 * u(rng), 5 * u(rng), 5 * u(rng));
      constexpr double h = 1e-6;
      const Eigen::Vector3d fd =
          (model::tipJacobian(leg, q + h * qd) - model::tipJacobian(leg, q - h * qd)) / (2 * h) * qd;
      EXPECT_LT((fd - model::tipJacobianRateTimesQd(leg, q, qd)).norm(), 1e-6);
    }
  }
}

// The paper's controller (the shipped file's mode is the closed loop).
Controller makeController(const std::string& gait = "tripod") {
  ControllerParams params = test::controllerConfig();
  params.mode = ControllerMode::Paper;
  return Controller(test::bruce(), params, test::gaitTable(), gait);
}

TEST(Controller, StandingFeedForwardCarriesTheWeight) {
  Controller c = makeController();
  plant::PlantState s;
  s.q = c.standingPosture();
  plant::JointCommand cmd;
  c.tick(s, {0, 0, 0}, cmd);
  const auto& forces = c.tipController().stanceForces();
  EXPECT_EQ(forces.status, StanceStatus::Balanced);
  double up = 0.0;
  for (const auto& f : forces.force) up += f.z();
  EXPECT_NEAR(up, test::bruce().totalMass() * 9.81, 1e-3);
  // With the feet where commanded the impedance adds nothing.
  for (int i = 0; i < 6; ++i) EXPECT_LT(c.tipController().leg(i).tau_impedance.norm(), 1e-6);
  // The femurs carry the load: about a sixth of the weight times the reach.
  for (int i = 0; i < 6; ++i) EXPECT_GT(std::abs(cmd.tau[3 * i + 1]), 10.0);
}

TEST(Controller, SaturatesAtPeakTorque) {
  Controller c = makeController();
  plant::PlantState s;
  s.q = c.standingPosture();
  s.q[1] += 0.5;  // FL femur far from its command: a huge impedance force
  plant::JointCommand cmd;
  c.tick(s, {0, 0, 0}, cmd);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(std::abs(cmd.tau[3 * i + k]), test::bruce().legs[static_cast<std::size_t>(i)].joints[static_cast<std::size_t>(k)].peak_torque);
  EXPECT_GT(c.tipController().leg(0).saturated, 0);
}

struct ModeAndFilter {
  ControllerMode mode;
  EstimatorFilter filter;
  const char* name;
  bool perception = false;
  bool path = false;  ///< a path of 2000 points handed over mid-walk and followed, with pose corrections
};
// What gtest (and so ctest's list) prints for a case's parameter: its name,
// not the struct's raw bytes.
void PrintTo(const ModeAndFilter& m, std::ostream* os) { *os << m.name; }
class ControllerModes : public ::testing::TestWithParam<ModeAndFilter> {};

// Both modes, and the closed loop with either state estimator: the contact
// detector, the estimator and the body feedback are in the tick as well.
TEST_P(ControllerModes, TenSecondWalkOnAKinematicPlantAllocatesAndThrowsNothing) {
  ControllerParams params = test::controllerConfig();
  params.mode = GetParam().mode;
  params.estimator.filter = GetParam().filter;
  params.perception.enabled = GetParam().perception;
  params.localization.enabled = GetParam().path;
  Controller c(test::bruce(), params, test::gaitTable(), "tripod");
  // A lidar's scan of level ground ahead, ten a second (perception).
  plant::HeightScan scan;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 24; ++j)
      scan.points[static_cast<std::size_t>(scan.count++)] =
          Eigen::Vector3d(0.6 + 0.06 * i, -0.7 + 0.06 * j, -0.39).cast<float>();
  plant::PlantState s;
  s.q = c.standingPosture();
  s.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, model::kGravity);  // standing still, level
  plant::JointCommand cmd;
  c.tick(s, {0.5, 0, 0}, cmd);  // first tick outside the count: nothing lazy left
  std::vector<Waypoint> path(2000);  // a zigzag ahead, 5 cm a point
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double x = 0.05 * static_cast<double>(i);
    path[i] = {x, 0.3 * std::sin(x), 0.0, false};
  }
  int fused = 0;
  bool odometry_moved = false;  // by a correction: it never should (REP 105)
  const diagnostics::AllocationCounter counter;
  bool threw = false;
  double worst_ratio = 0.0;
  try {
    for (int k = 0; k < 8000; ++k) {
      const trajectory::Twist twist = k < 4000 ? trajectory::Twist{0.5, 0, 0} : trajectory::Twist{0.3, 0.05, 0.2};
      s.time += c.period();
      if (GetParam().path && k == 2000 && c.setPath(path, 0.4, 0.2) != PathError::None) break;
      if (GetParam().path && k % 400 == 0) {  // a SLAM's pose, 0.2 s late, 3 cm off the odometry
        const BodyEstimate before = c.estimate();
        PoseCorrection pose;
        pose.stamp = s.time - 0.2;
        pose.x = before.position.x() + 0.03;
        pose.y = before.position.y();
        pose.covariance = 1e-4 * Eigen::Matrix3d::Identity();
        fused += c.correctPose(pose, s.time) == CorrectionResult::Fused ? 1 : 0;
        odometry_moved = odometry_moved || c.estimate().position != before.position;
      }
      if (k % 80 == 0) {
        scan.stamp = s.time;
        c.setHeightScan(scan, s.time);
      }
      c.tick(s, twist, cmd);
      // The plant does what was asked: joints at the commanded positions.
      for (int i = 0; i < 6; ++i) {
        s.q.segment<3>(3 * i) = c.tipController().leg(i).q_des;
        s.qd.segment<3>(3 * i) = c.tipController().leg(i).qd_des;
        for (int j = 0; j < 3; ++j) {
          const double peak = test::bruce().legs[static_cast<std::size_t>(i)].joints[static_cast<std::size_t>(j)].peak_torque;
          worst_ratio = std::max(worst_ratio, std::abs(cmd.tau[3 * i + j]) / peak);
        }
      }
      if (!cmd.tau.allFinite()) break;
    }
  } catch (...) {
    threw = true;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_FALSE(threw);
  EXPECT_TRUE(cmd.tau.allFinite());
  EXPECT_LE(worst_ratio, 1.0);
  EXPECT_GT(worst_ratio, 0.05);
  if (GetParam().perception) {
    EXPECT_EQ(c.elevationMap().scans, 100);
  }
  if (GetParam().path) {
    EXPECT_TRUE(c.path().active);
    EXPECT_GT(c.path().twist.vx, 0.1);  // the follower, not the command, drives the walk
    EXPECT_GE(fused, 15);
    EXPECT_FALSE(odometry_moved);
    EXPECT_NE(c.mapEstimate().position, c.estimate().position);
  }
}

INSTANTIATE_TEST_SUITE_P(Controller, ControllerModes,
                         ::testing::Values(ModeAndFilter{ControllerMode::Paper, EstimatorFilter::LinearKf, "Paper"},
                                           ModeAndFilter{ControllerMode::ClosedLoop, EstimatorFilter::LinearKf, "ClosedLoop"},
                                           ModeAndFilter{ControllerMode::ClosedLoop, EstimatorFilter::InvariantEkf,
                                                         "ClosedLoopInvariantEkf"},
                                           ModeAndFilter{ControllerMode::ClosedLoop, EstimatorFilter::LinearKf,
                                                         "ClosedLoopPerceiving", true},
                                           ModeAndFilter{ControllerMode::ClosedLoop, EstimatorFilter::LinearKf,
                                                         "ClosedLoopFollowingAPath", false, true}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace leggo::control
