#pragma once
// One leg as an orocos-KDL chain, built from the robot description (body
// frame base, coxa yaw, femur and tibia pitch; the link inertias of the
// description), and KDL's generic recursive Newton–Euler solver on it: the
// independent reference the tick's own leg dynamics (leg_dynamics.hpp) and
// the kinematics are cross-checked against. The body is the fixed base: the
// torques hold and accelerate the leg's own links. All KDL storage is made at
// construction; torques() allocates nothing.

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <memory>

#include "leggo/model/leg_kinematics.hpp"

namespace leggo::control {

/// The KDL chain of one leg from the body frame (fixed mount, then the three
/// joints): shared with the tests that cross-check the kinematics.
KDL::Chain legChain(const model::LegModel& leg);
/// The three jointed segments alone, from the coxa pivot in the leg frame.
void appendLegSegments(KDL::Chain& chain, const model::LegModel& leg);

class KdlLegDynamics {
 public:
  KdlLegDynamics(const model::LegModel& leg, const Eigen::Vector3d& gravity_body);
  KdlLegDynamics(const KdlLegDynamics&) = delete;
  KdlLegDynamics& operator=(const KdlLegDynamics&) = delete;

  /// τ = M(q) q̈ + C(q, q̇) q̇ + G(q), N·m. Returns false (τ zero) if KDL fails.
  bool torques(const model::JointVector& q, const model::JointVector& qd,
               const model::JointVector& qdd, model::JointVector& tau);

 private:
  KDL::Chain chain_;
  std::unique_ptr<KDL::ChainIdSolver_RNE> solver_;
  KDL::JntArray q_, qd_, qdd_, tau_;
  KDL::Wrenches external_;
};

}  // namespace leggo::control
