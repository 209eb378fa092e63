// The invariant EKF on synthetic measurements with a known body motion
// (estimator_motion.hpp): it must follow the motion with its own attitude
// (the gyro integrated, not the IMU's), take a wrong starting tilt off with
// gravity and the feet, measure the gyro bias standing still, keep a
// slipping foot from dragging the body. Against the simulator's ground
// truth: test_scenario_run's invariant-EKF test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "config_fixtures.hpp"
#include "estimator_motion.hpp"
#include "leggo/control/invariant_ekf.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"

namespace leggo::control {
namespace {

using test::allDown;
using test::kDt;
using test::measured;
using test::Motion;
using test::pointFooted;
using test::standingStill;

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

StateEstimatorParams ekfParams() {
  StateEstimatorParams p = test::controllerConfig().estimator;
  p.filter = EstimatorFilter::InvariantEkf;
  return p;
}

TEST(InvariantEkf, FollowsABodyMovingAndTurningOverStillFeet) {
  const model::RobotModel robot = pointFooted();
  const InvariantEkfModel model(robot, ekfParams(), kDt);
  InvariantEkfData data;
  const Motion motion(robot);
  plant::PlantState state;
  const LegContacts contacts = allDown();
  double worst_position = 0.0, worst_velocity = 0.0, worst_yaw = 0.0, worst_tilt = 0.0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k < 2400; ++k) {
    const double t = k * kDt;
    motion.measure(t, state);
    // The IMU's own attitude says nothing after the start: the filter must
    // not use it (here it is rolled 5° after the first tick).
    if (k > 0) state.imu.orientation = state.imu.orientation * Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitX());
    estimateInvariant(model, data, state, measured(robot, state), contacts);
    if (k == 0) start = data.body.position;
    const Eigen::Vector3d moved = data.body.position - start;
    worst_position = std::max(worst_position, (moved - (motion.position(t) - motion.p0)).norm());
    worst_velocity = std::max(worst_velocity, (data.body.velocity - motion.velocity(t)).norm());
    worst_yaw = std::max(worst_yaw, std::abs(yawOf(data.body.orientation) - motion.yaw(t)));
    worst_tilt = std::max(worst_tilt, (data.body.orientation * Eigen::Vector3d::UnitZ()).head<2>().norm());
  }
  EXPECT_EQ(counter.count(), 0u);
  // Exact measurements from rest: the lag behind a 0.7 Hz motion of a
  // filter whose attitude integrates a gyro sample held over a tick.
  EXPECT_LT(worst_position, 1e-3);
  EXPECT_LT(worst_velocity, 1e-2);
  EXPECT_LT(worst_yaw, 1e-3);
  EXPECT_LT(worst_tilt, 1e-3);  // level all along, though the IMU's attitude said 5° of roll
  EXPECT_EQ(data.body.stance_legs, 6);
}

TEST(InvariantEkf, TakesAWrongStartingTiltOffWithGravityAndTheFeet) {
  // The body stands level; the IMU's attitude at the start says 0.5° of
  // roll. Standing, a tilt error and an accelerometer bias look alike (both
  // turn the measured specific force); the filter splits the 0.5° between
  // them in proportion to their priors, tilt_prior² against
  // (accel_bias_prior / g)², and then the feet hold the split: a level body
  // that the accelerometer, less the bias estimate, must show level too.
  // How fast: a tilt error is a constant acceleration error, told from the
  // velocity's random walk only after T ≈ q / σ_a², q the acceleration
  // noise's density — tens of seconds at the shipped accel_noise (which
  // stands for what the held 100 Hz sample leaves out in a walk), so this
  // exact synthetic accelerometer is given an accelerometer's own noise.
  const model::RobotModel robot = pointFooted();
  StateEstimatorParams params = ekfParams();
  params.invariant.accel_noise = 0.02;  // m/s²/√Hz
  const InvariantEkfModel model(robot, params, kDt);
  InvariantEkfData data;
  Motion still = standingStill(robot);
  plant::PlantState state;
  const LegContacts contacts = allDown();
  const double wrong = 0.5 * std::numbers::pi / 180.0;  // rad
  for (int k = 0; k < 8000; ++k) {
    still.measure(k * kDt, state);
    state.imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(wrong, Eigen::Vector3d::UnitX()));
    estimateInvariant(model, data, state, measured(robot, state), contacts);
  }
  const double roll = std::asin((data.body.orientation * Eigen::Vector3d::UnitY()).z());
  const double tilt_var = params.invariant.tilt_prior * params.invariant.tilt_prior;
  const double bias_var = std::pow(params.invariant.accel_bias_prior / model::kGravity, 2);
  const double expected_left = wrong * bias_var / (tilt_var + bias_var);  // rad of roll the prior keeps
  EXPECT_NEAR(roll, expected_left, 0.25 * expected_left) << "started at " << wrong;
  // The accelerometer, less the bias estimate, turned by the estimate: gravity, vertical.
  const Eigen::Vector3d f = data.body.orientation * (state.imu.linear_acceleration - data.accel_bias);
  EXPECT_LT(f.head<2>().norm(), 0.02 * wrong * model::kGravity);
  EXPECT_LT(data.body.velocity.norm(), 1e-3);
}

TEST(InvariantEkf, MeasuresTheGyroBiasStandingStill) {
  const model::RobotModel robot = pointFooted();
  const StateEstimatorParams params = ekfParams();
  const InvariantEkfModel model(robot, params, kDt);
  InvariantEkfData data;
  Motion still = standingStill(robot);
  const Eigen::Vector3d bias(1e-3, -2e-3, 5e-4);  // rad/s
  plant::PlantState state;
  const LegContacts contacts = allDown();
  for (int k = 0; k < 2400; ++k) {
    const double t = k * kDt;
    still.measure(t, state);
    state.imu.angular_velocity += bias;
    state.imu.stamp = std::floor(t * 100.0) / 100.0;  // a new gyro sample at 100 Hz
    estimateInvariant(model, data, state, measured(robot, state), contacts);
  }
  EXPECT_GT(data.still_samples, 200);
  EXPECT_LT((data.body.gyro_bias - bias).norm(), 5e-5);
  // The heading: the integral of the bias until it was known, less what
  // the fixed feet took off meanwhile: at most the drift of the time it
  // took to be still (settled feet, joint speeds averaged still for twice
  // their averaging time) and a tenth of a second to converge.
  const double unknown_for = params.settle_time + 2.0 * params.still_averaging + 0.1;
  EXPECT_LT(std::abs(yawOf(data.body.orientation)), bias.z() * unknown_for);
}

TEST(InvariantEkf, ASlippingFootDoesNotDragTheBody) {
  const model::RobotModel robot = pointFooted();
  const InvariantEkfModel model(robot, ekfParams(), kDt);
  InvariantEkfData data;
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
    estimateInvariant(model, data, state, measured(robot, state), contacts);
    if (k > 700) used_after = data.body.stance_legs;
  }
  EXPECT_LT((data.body.position - before).norm(), 1e-3);
  EXPECT_EQ(used_after, 6);  // anchored again where it now stands
}

// The creep of estimator_motion.hpp, with the feet allowed to turn the heading or not.
double headingErrorWithACreepingFoot(bool feet_correct_heading) {
  const model::RobotModel robot = pointFooted();
  StateEstimatorParams params = ekfParams();
  params.feet_correct_heading = feet_correct_heading;
  const InvariantEkfModel model(robot, params, kDt);
  InvariantEkfData data;
  const LegContacts contacts = allDown();
  return test::worstHeadingWithACreepingFoot(robot, [&](const plant::PlantState& s) -> const BodyEstimate& {
    estimateInvariant(model, data, s, measured(robot, s), contacts);
    return data.body;
  });
}

TEST(InvariantEkf, AFootCreepingSidewaysDoesNotTurnTheHeading) {
  // The filter's attitude is the gyro integrated, exact here: with the
  // heading a consider state only the gyro moves it, and what is left is
  // the integration's own lag behind a 0.7 Hz turn (the bound of
  // FollowsABodyMovingAndTurningOverStillFeet).
  const double by_the_feet = headingErrorWithACreepingFoot(true);
  const double by_the_gyro = headingErrorWithACreepingFoot(false);
  std::printf("heading error with a creeping foot: %.3g rad by the feet, %.3g by the gyro\n", by_the_feet,
              by_the_gyro);
  EXPECT_GT(by_the_feet, 1e-3);
  EXPECT_LT(by_the_gyro, 1e-3);
  EXPECT_LT(by_the_gyro, 0.1 * by_the_feet);
}

TEST(InvariantEkf, AFootSlidingAgainstTheOthersIsOutvoted) {
  const model::RobotModel robot = pointFooted();
  const InvariantEkfModel model(robot, ekfParams(), kDt);
  InvariantEkfData data;
  const LegContacts contacts = allDown();
  const test::SlideOutcome out = test::slideOneFoot(robot, [&](const plant::PlantState& s) -> const BodyEstimate& {
    estimateInvariant(model, data, s, measured(robot, s), contacts);
    return data.body;
  });
  EXPECT_GT(out.outvoted, 5);
  EXPECT_EQ(out.used_while_sliding, 0);
  EXPECT_LT(out.moved, 1e-3);
  EXPECT_EQ(out.used_after, 6);
}

TEST(InvariantEkf, StartsOnTheGroundUnderTheBodyAsTheLinearFilterDoes) {
  const model::RobotModel& robot = test::bruce();
  const InvariantEkfModel model(robot, ekfParams(), kDt);
  InvariantEkfData data;
  const StateEstimatorModel linear_model(robot, test::controllerConfig().estimator, kDt);
  StateEstimatorData linear;
  plant::PlantState state;
  for (std::size_t i = 0; i < 6; ++i)
    state.q.segment<3>(static_cast<Eigen::Index>(3 * i)) =
        model::inverseKinematics(robot.legs[i], robot.legs[i].nominal_foothold).q;
  state.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, model::kGravity);
  estimateInvariant(model, data, state, measured(robot, state), allDown());
  estimateState(linear_model, linear, state, measured(robot, state), allDown());
  EXPECT_NEAR(data.body.position.z(), robot.stance_height, 1e-6);
  EXPECT_LT((data.body.position - linear.body.position).norm(), 1e-9);
  EXPECT_NEAR(data.body.height, linear.body.height, 1e-12);
}

}  // namespace
}  // namespace leggo::control
