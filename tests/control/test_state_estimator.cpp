// The state estimator on synthetic measurements with a known body motion:
// feet fixed in the world, the body moving and turning above them, the
// joints from inverse kinematics of where each foot then is in the body
// frame, their velocities from the Jacobian, the IMU reading the motion's
// exact acceleration and rate. The estimate must follow the known motion;
// a gyro bias must be measured while standing still and its heading drift
// taken off; a slipping foot must not drag the body. (Against the
// simulator's ground truth: test_scenario_run's StateEstimation test.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "estimator_motion.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace leggo::control {
namespace {

using test::allDown;
using test::kDt;
using test::measured;
using test::Motion;
using test::pointFooted;
using test::standingStill;


TEST(StateEstimator, FollowsABodyMovingAndTurningOverStillFeet) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorModel model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData data;
  const Motion motion(robot);
  plant::PlantState state;
  const LegContacts contacts = allDown();
  double worst_position = 0.0, worst_velocity = 0.0, worst_yaw = 0.0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k < 2400; ++k) {
    const double t = k * kDt;
    motion.measure(t, state);
    estimateState(model, data, state, measured(robot, state), contacts);
    if (k == 0) start = data.body.position;
    const Eigen::Vector3d moved = data.body.position - start;
    worst_position = std::max(worst_position, (moved - (motion.position(t) - motion.p0)).norm());
    worst_velocity = std::max(worst_velocity, (data.body.velocity - motion.velocity(t)).norm());
    const Eigen::Vector3d x = data.body.orientation * Eigen::Vector3d::UnitX();
    worst_yaw = std::max(worst_yaw, std::abs(std::atan2(x.y(), x.x()) - motion.yaw(t)));
  }
  EXPECT_EQ(counter.count(), 0u);
  // Exact measurements from rest: what is left is the filter's lag behind a
  // 0.7 Hz motion (the acceleration held over a tick), well under a millimetre.
  EXPECT_LT(worst_position, 5e-4);
  EXPECT_LT(worst_velocity, 5e-3);
  EXPECT_LT(worst_yaw, 1e-9);  // the heading is the IMU's: no bias, nothing taken off
  EXPECT_EQ(data.body.stance_legs, 6);
}

TEST(StateEstimator, StartsOnTheGroundUnderTheBody) {
  // Round feet on their nominal footholds: the body's height above the
  // ground is the description's stance height.
  const model::RobotModel& robot = test::bruce();
  const StateEstimatorModel model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData data;
  plant::PlantState state;
  for (std::size_t i = 0; i < 6; ++i)
    state.q.segment<3>(static_cast<Eigen::Index>(3 * i)) =
        model::inverseKinematics(robot.legs[i], robot.legs[i].nominal_foothold).q;
  state.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, model::kGravity);
  estimateState(model, data, state, measured(robot, state), allDown());
  EXPECT_NEAR(data.body.position.x(), 0.0, 1e-9);
  EXPECT_NEAR(data.body.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(data.body.position.z(), robot.stance_height, 1e-6);
}

TEST(StateEstimator, MeasuresTheGyroBiasStandingStillAndTakesItsHeadingDriftOff) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorParams& params = test::controllerConfig().estimator;
  const StateEstimatorModel model(robot, params, kDt);
  StateEstimatorData data;
  Motion still = standingStill(robot);
  const Eigen::Vector3d bias(1e-3, -2e-3, 5e-4);  // rad/s
  plant::PlantState state;
  const LegContacts contacts = allDown();
  for (int k = 0; k < 1600; ++k) {
    const double t = k * kDt;
    still.measure(t, state);
    // As an AHRS without a magnetometer reports it: heading = ∫ biased yaw rate.
    state.imu.angular_velocity += bias;
    state.imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(bias.z() * t, Eigen::Vector3d::UnitZ()));
    estimateState(model, data, state, measured(robot, state), contacts);
  }
  EXPECT_LT((data.gyro_bias - bias).norm(), 1e-12);
  EXPECT_LT(data.body.angular_velocity.norm(), 1e-12);
  // Heading: the bias was unknown until the feet settled and the averaged
  // joint speeds had been still for twice their averaging time (0.22 s, a
  // drift of 1.1e-4 rad), but in the stand the filter started in, the mean
  // is taken off all the time since the start: what remains is a tick's.
  const Eigen::Vector3d x = data.body.orientation * Eigen::Vector3d::UnitX();
  const double unknown_for = params.settle_time + 2.0 * params.still_averaging;
  EXPECT_GT(bias.z() * unknown_for, 100.0 * bias.z() * kDt);
  EXPECT_LT(std::abs(std::atan2(x.y(), x.x())), bias.z() * kDt);
}

TEST(StateEstimator, LearnsTheVerticalGyroBiasFromTheFeetWhileMoving) {
  // Never still (the body sways and turns over its feet), so the still mean
  // never measures the bias: told the feet may turn the heading, the
  // filter's heading and bias states must take it from the stance feet, which turn in the body frame as the body
  // turns, whatever the gyro says.
  // The feet here are fixed exactly: told so (no slip random walk), the
  // filter must find all of the bias; with the shipped slip allowance it
  // takes most of a minute for a fraction (a turning tripod is also a slip).
  const model::RobotModel robot = pointFooted();
  StateEstimatorParams params = test::controllerConfig().estimator;
  params.foot_drift = 1e-5;  // m/√s
  params.feet_correct_heading = true;  // the shipped file leaves the heading to the gyro
  const StateEstimatorModel model(robot, params, kDt);
  StateEstimatorData data;
  const Motion motion(robot);
  const double bias = 2.0 * params.yaw_bias_prior;  // rad/s
  plant::PlantState state;
  const LegContacts contacts = allDown();
  const int ticks = 8000;  // 10 s
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    motion.measure(t, state);
    state.imu.angular_velocity.z() += bias;
    state.imu.orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(motion.yaw(t) + bias * t, Eigen::Vector3d::UnitZ()));
    estimateState(model, data, state, measured(robot, state), contacts);
  }
  EXPECT_EQ(data.still_samples, 0);
  EXPECT_NEAR(data.body.gyro_bias.z(), bias, 0.05 * bias);
  const double t_end = (ticks - 1) * kDt;
  const Eigen::Vector3d x = data.body.orientation * Eigen::Vector3d::UnitX();
  // The IMU's heading is 4 mrad off by now; the estimate's must be a
  // twentieth of that at most.
  EXPECT_LT(std::abs(std::atan2(x.y(), x.x()) - motion.yaw(t_end)), 0.05 * bias * t_end);
}

TEST(StateEstimator, ASlippingFootDoesNotDragTheBody) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorModel model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData data;
  Motion still = standingStill(robot);
  plant::PlantState state;
  const LegContacts contacts = allDown();
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
  int used_after = 0;
  for (int k = 0; k < 1200; ++k) {
    const double t = k * kDt;
    if (k == 600) {
      before = data.body.position;
      still.feet[0] += Eigen::Vector3d(0.04, -0.03, 0.0);  // the front-left foot slides 5 cm in one tick
    }
    still.measure(t, state);
    estimateState(model, data, state, measured(robot, state), contacts);
    if (k > 700) used_after = data.body.stance_legs;
  }
  EXPECT_LT((data.body.position - before).norm(), 1e-3);
  EXPECT_EQ(used_after, 6);  // anchored again where it now stands
}

// The creep of estimator_motion.hpp through the linear KF with `params`:
// the heading's worst error and where the body ends.
struct CreepOutcome {
  double worst_heading = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

CreepOutcome creepingFoot(const StateEstimatorParams& params) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorModel model(robot, params, kDt);
  StateEstimatorData data;
  const LegContacts contacts = allDown();
  CreepOutcome out;
  out.worst_heading = test::worstHeadingWithACreepingFoot(robot, [&](const plant::PlantState& s) -> const BodyEstimate& {
    estimateState(model, data, s, measured(robot, s), contacts);
    return data.body;
  });
  out.position = data.body.position;
  return out;
}

// The shipped file's estimator, with the feet allowed to turn the heading or not.
StateEstimatorParams feetTurnTheHeading(bool feet_correct_heading) {
  StateEstimatorParams params = test::controllerConfig().estimator;
  params.feet_correct_heading = feet_correct_heading;
  return params;
}

TEST(StateEstimator, AFootCreepingSidewaysDoesNotTurnTheHeading) {
  // Let the feet turn the heading and the creep turns it (so this test can
  // fail); leave it to the gyro (the shipped file) and it stays the IMU's.
  const double by_the_feet = creepingFoot(feetTurnTheHeading(true)).worst_heading;
  const double by_the_gyro = creepingFoot(feetTurnTheHeading(false)).worst_heading;
  std::printf("heading error with a creeping foot: %.3g rad by the feet, %.3g by the gyro\n", by_the_feet,
              by_the_gyro);
  EXPECT_GT(by_the_feet, 1e-3);
  EXPECT_LT(by_the_gyro, 1e-9);
}

TEST(StateEstimator, WithTheGyrosHeadingItsUncertaintyMovesNoPosition) {
  // The gyro carries the heading (the shipped file), so how uncertain that
  // heading is must not change where the feet put the body. Held as a
  // consider state, its covariance tied the feet's corrections to it, and
  // the creeping foot's read of a turn went into the position sideways (on
  // the soak, up to nearly 1 % of the distance, growing with the heading's
  // variance).
  const StateEstimatorParams shipped = test::controllerConfig().estimator;
  StateEstimatorParams hundredfold = shipped;  // the heading's noise, bias prior and bias drift
  hundredfold.heading_noise *= 100.0;
  hundredfold.yaw_bias_prior *= 100.0;
  hundredfold.yaw_bias_drift *= 100.0;
  const Eigen::Vector3d moved = creepingFoot(hundredfold).position - creepingFoot(shipped).position;
  std::printf("position moved by the heading's uncertainty: %.3g m\n", moved.norm());
  EXPECT_LT(moved.norm(), 1e-12);
}

TEST(StateEstimator, AFootSlidingAgainstTheOthersIsOutvoted) {
  // It must be refused before any correction whenever it has settled
  // again, and the body must not follow it.
  const model::RobotModel robot = pointFooted();
  const StateEstimatorModel model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData data;
  const LegContacts contacts = allDown();
  const diagnostics::AllocationCounter counter;
  const test::SlideOutcome out = test::slideOneFoot(robot, [&](const plant::PlantState& s) -> const BodyEstimate& {
    estimateState(model, data, s, measured(robot, s), contacts);
    return data.body;
  });
  EXPECT_EQ(counter.count(), 0u);
  // Outvoted whenever it had settled again (it re-anchors each time), never used.
  EXPECT_GT(out.outvoted, 5);
  EXPECT_EQ(out.used_while_sliding, 0);
  EXPECT_LT(out.moved, 1e-3);
  EXPECT_EQ(out.used_after, 6);  // anchored again where it stopped
}

// The tibia's angular velocity against finite differences of its frame,
// built from the tip Jacobian alone: e = ∂tip/∂q3 (the direction the knee
// bend moves the foot), a = ∂tip/∂q3 × ∂tip/∂q2 (the pitch axis), e × a.
Eigen::Matrix3d tibiaFrame(const model::LegModel& leg, const model::JointVector& q) {
  const Eigen::Matrix3d j = model::tipJacobian(leg, q);
  const Eigen::Vector3d e = j.col(2).normalized();
  const Eigen::Vector3d a = j.col(2).cross(j.col(1)).normalized();
  Eigen::Matrix3d f;
  f << e, a, e.cross(a);
  return f;
}

// The body held still (a front foot caught on a riser) while the four feet
// behind slide back together at 0.1 m/s for a second, their joints showing
// it: four of six agree, so the vote cannot refuse them. `lean`: the
// horizontal share of those feet's ground force (their vertical 100 N; the
// front feet's force stays vertical). Returns how far the estimate moved.
double movedWhileTheFeetBehindSlide(double lean) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorModel model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData data;
  Motion still = standingStill(robot);
  plant::PlantState state;
  LegContacts contacts = allDown();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const bool behind = i != 0 && i != 3;  // all but FL and FR
    contacts[i].force = Eigen::Vector3d(behind ? -lean * 100.0 : 0.0, 0.0, 100.0);  // N, body frame (level)
  }
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
  for (int k = 0; k < 1600; ++k) {
    if (k == 800) before = data.body.position;
    for (std::size_t i : {1u, 2u, 4u, 5u}) slide(still, i, Eigen::Vector3d(k >= 800 ? -0.1 : 0.0, 0.0, 0.0));
    still.measure(k * kDt, state);
    estimateState(model, data, state, measured(robot, state), contacts);
  }
  return (data.body.position - before).norm();
}

TEST(StateEstimator, FeetPushingHarderSidewaysThanTheSlipRatioDoNotCarryTheBody) {
  // Standing straight down, the sliding feet outvote the two still ones and
  // carry the estimate along (so this test can fail); pushing back as
  // sliding feet do, beyond the shipped slip_ratio, they read nothing.
  const double slip_ratio = test::controllerConfig().estimator.slip_ratio;
  const double upright = movedWhileTheFeetBehindSlide(0.0);
  const double leaning = movedWhileTheFeetBehindSlide(1.2 * slip_ratio);
  std::printf("estimate moved while four feet slid 0.1 m: %.3g m standing upright, %.3g m leaning\n", upright,
              leaning);
  EXPECT_GT(upright, 0.05);
  EXPECT_LT(leaning, 0.005);
}

TEST(LegKinematics, TibiaAngularVelocityMatchesFiniteDifferencesOfItsFrame) {
  const auto& robot = test::bruce();
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& leg = robot.legs[i];
    const model::JointVector q = model::inverseKinematics(leg, leg.nominal_foothold).q + model::JointVector(0.2, -0.1, 0.15);
    const model::JointVector qd(0.7, -1.1, 0.4);
    const double h = 1e-6;
    const Eigen::Matrix3d rate = (tibiaFrame(leg, q + h * qd) - tibiaFrame(leg, q - h * qd)) / (2.0 * h);
    const Eigen::Matrix3d skew = rate * tibiaFrame(leg, q).transpose();
    const Eigen::Vector3d fd(skew(2, 1), skew(0, 2), skew(1, 0));
    EXPECT_LT((model::tibiaAngularVelocity(leg, q, qd) - fd).norm(), 1e-6) << "leg " << i;
  }
}

}  // namespace
}  // namespace leggo::control
