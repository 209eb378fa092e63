#pragma once
// A known body motion for the state estimators' tests (test_state_estimator,
// test_invariant_ekf): feet fixed in the world, the body moving and turning
// above them, the joints from inverse kinematics of where each foot then is
// in the body frame, their velocities from the Jacobian, the IMU reading the
// motion's exact acceleration and rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "bruce.hpp"
#include "leggo/control/contact_detector.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::test {

using control::LegContacts;
using control::MeasuredLegs;

inline constexpr double kDt = 1.0 / 800.0;

// Point feet: a round foot's rolling moves its centre, which fixed feet do not.
inline model::RobotModel pointFooted() {
  model::RobotModel robot = bruce();
  robot.foot_radius = 0.0;
  return robot;
}

inline MeasuredLegs measured(const model::RobotModel& robot, const plant::PlantState& state) {
  MeasuredLegs legs;
  control::measureLegs(robot, state.q, legs);
  return legs;
}

inline LegContacts allDown() {
  LegContacts c;
  for (auto& leg : c) {
    leg.contact = true;
    leg.probability = 1.0;
  }
  return c;
}

// A body moving and yawing over six still feet, from rest:
// p = p0 + A (1 − cos w t), ψ = Ψ (1 − cos w t), level. Fills the joints and the IMU of the plant state.
struct Motion {
  const model::RobotModel& robot;
  Eigen::Vector3d amplitude{0.03, 0.02, 0.01};
  double yaw_amplitude = 0.06;
  double w = 2.0 * std::numbers::pi * 0.7;
  Eigen::Vector3d p0{0.0, 0.0, 0.0};
  std::array<Eigen::Vector3d, 6> feet;  // world
  std::array<Eigen::Vector3d, 6> foot_velocity{};  // world: a slipping foot's, which its joints then show

  explicit Motion(const model::RobotModel& r) : robot(r) {
    p0.z() = r.stance_height;
    for (std::size_t i = 0; i < feet.size(); ++i) {
      feet[i] = p0 + r.legs[i].nominal_foothold;
      foot_velocity[i].setZero();
    }
  }
  Eigen::Vector3d position(double t) const { return p0 + amplitude * (1.0 - std::cos(w * t)); }
  Eigen::Vector3d velocity(double t) const { return amplitude * w * std::sin(w * t); }
  Eigen::Vector3d acceleration(double t) const { return amplitude * w * w * std::cos(w * t); }
  double yaw(double t) const { return yaw_amplitude * (1.0 - std::cos(w * t)); }
  double yawRate(double t) const { return yaw_amplitude * w * std::sin(w * t); }

  void measure(double t, plant::PlantState& s) const {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d omega(0.0, 0.0, yawRate(t));  // body frame (level, so also world)
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(3 * i);
      const Eigen::Vector3d tip = r.transpose() * (feet[i] - position(t));
      const auto ik = model::inverseKinematics(robot.legs[i], tip);
      ASSERT_EQ(ik.status, model::IkStatus::Ok);
      // ṙ (body frame) of a foot: −ω × r + Rᵀ (ḟ − ṗ), ḟ zero but for a slip.
      const Eigen::Vector3d tip_rate = -omega.cross(tip) + r.transpose() * (foot_velocity[i] - velocity(t));
      model::JointVector qd;
      ASSERT_EQ(model::jointVelocities(robot.legs[i], ik.q, tip_rate, qd), model::VelocityStatus::Ok);
      s.q.segment<3>(k) = ik.q;
      s.qd.segment<3>(k) = qd;
    }
    s.time = t;
    s.imu.orientation = Eigen::Quaterniond(r);
    s.imu.angular_velocity = omega;
    s.imu.linear_acceleration = r.transpose() * (acceleration(t) + Eigen::Vector3d(0.0, 0.0, model::kGravity));
    s.imu.stamp = t;
  }
};

// Slides foot `leg` at `velocity` (world, m/s) for one tick of the test's
// period, its joints showing it (call before measure()).
inline void slide(Motion& m, std::size_t leg, const Eigen::Vector3d& velocity) {
  m.foot_velocity[leg] = velocity;
  m.feet[leg] += kDt * velocity;
}

// The body standing still over its feet.
inline Motion standingStill(const model::RobotModel& robot) {
  Motion m(robot);
  m.amplitude.setZero();
  m.yaw_amplitude = 0.0;
  return m;
}

// Slipping feet, for either filter: `tick(state)` runs the filter on the
// plant state and returns its BodyEstimate.

// The body sways and turns over its feet (never still, so no still mean)
// while the front-left foot creeps sideways to its lever at 2 cm/s from the
// first second on, its joints showing it: slower than either gate tells
// from noise. The IMU is exact. Returns the heading's worst error.
template <class Tick>
double worstHeadingWithACreepingFoot(const model::RobotModel& robot, Tick tick) {
  Motion motion(robot);
  const Eigen::Vector3d& lever = robot.legs[0].nominal_foothold;
  const Eigen::Vector3d creep = 0.02 * Eigen::Vector3d(-lever.y(), lever.x(), 0.0).normalized();  // m/s
  plant::PlantState state;
  double worst = 0.0;
  for (int k = 0; k < 4800; ++k) {
    const double t = k * kDt;
    slide(motion, 0, k >= 800 ? creep : Eigen::Vector3d::Zero());
    motion.measure(t, state);
    const Eigen::Vector3d x = tick(state).orientation * Eigen::Vector3d::UnitX();
    worst = std::max(worst, std::abs(std::atan2(x.y(), x.x()) - motion.yaw(t)));
  }
  return worst;
}

struct SlideOutcome {
  int outvoted = 0;            ///< ticks of the slide with exactly one foot outvoted
  int used_while_sliding = 0;  ///< ticks of the slide on which all six feet corrected the estimate
  int used_after = 0;          ///< feet correcting it at the end
  double moved = 0.0;          ///< m the body's estimate moved from the slide's start to the end
};

// The body stands still while the front-left foot slides at 0.3 m/s for
// 0.2 s (from 0.75 s), its joints showing it; the five others read a still body.
template <class Tick>
SlideOutcome slideOneFoot(const model::RobotModel& robot, Tick tick) {
  Motion still = standingStill(robot);
  plant::PlantState state;
  SlideOutcome out;
  Eigen::Vector3d before = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
  for (int k = 0; k < 1200; ++k) {
    const double t = k * kDt;
    const bool sliding = k >= 600 && k < 760;
    if (k == 600) before = last;
    slide(still, 0, sliding ? Eigen::Vector3d(0.3, 0.0, 0.0) : Eigen::Vector3d::Zero());
    still.measure(t, state);
    const control::BodyEstimate& body = tick(state);
    last = body.position;
    if (sliding && body.outvoted_legs == 1) ++out.outvoted;
    if (sliding && body.stance_legs > 5) ++out.used_while_sliding;
    if (k > 900) out.used_after = body.stance_legs;
  }
  out.moved = (last - before).norm();
  return out;
}

}  // namespace leggo::test
