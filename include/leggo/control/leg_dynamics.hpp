#pragma once
// Inverse dynamics of one leg, τ = M(q) q̈ + C(q, q̇) q̇ + G(q): the recursive
// Newton–Euler algorithm written out for Bruce's three-joint leg (coxa yaw
// about z, femur pitch about −y, tibia pitch about +y, each link's frame at
// its joint, the next joint `length` along its x). The tick calls it twelve
// times (the Tip Controller's feed-forward and the contact detector's force
// estimate, six legs each); KDL's generic solver took 0.7 µs a call here,
// written out for this chain it takes 0.12 µs (bench/bench_kinematics). KDL's chain of the same
// description (kdl_leg_dynamics.hpp) is the reference the tests hold it to,
// and MuJoCo's mj_inverse the second one. The body is the fixed base: the
// torques hold and accelerate the leg's own links. Plain values, no
// allocation.

#include <Eigen/Core>
#include <array>

#include "leggo/model/leg_kinematics.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::control {

class LegDynamics {
 public:
  LegDynamics() = default;
  /// gravity_body: the gravity vector in the body frame, m/s².
  LegDynamics(const model::LegModel& leg, const Eigen::Vector3d& gravity_body);

  /// τ = M(q) q̈ + C(q, q̇) q̇ + G(q), N·m.
  void torques(const model::JointVector& q, const model::JointVector& qd, const model::JointVector& qdd,
               model::JointVector& tau) const;

 private:
  std::array<model::LinkInertia, model::kJointsPerLeg> links_{};  ///< the description's: com in each link's frame
  double coxa_ = 0.0, femur_ = 0.0;                  ///< m: joint 2 from joint 1, joint 3 from joint 2
  Eigen::Vector3d gravity_leg_ = Eigen::Vector3d::Zero();  ///< m/s², in the leg frame at the coxa pivot
};

}  // namespace leggo::control
