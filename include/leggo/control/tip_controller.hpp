#pragma once
// The Tip Controller: commanded tip states to joint torques for all six legs.
//   1. Inverse kinematics: desired tip position and velocity -> q_des, q̇_des
//      (and q̈_des from the tip acceleration: q̈ = J⁻¹ (ẍ − J̇ q̇)).
//   2. Inverse dynamics: τ_ID = RNE(q_des, q̇_des, q̈_des) of the leg's links.
//   3. Stance forces: ground reaction forces f that hold the body (stance
//      force solver), mapped to τ_stance = −Jᵀ f (the foot pushes with −f).
//   4. Task-frame impedance: F = Kp (X_des − X) + Kv (Ẋ_des − Ẋ), with X, Ẋ
//      from the measured joints through FK and the Jacobian;
//      τ = Jᵀ F + τ_ID + τ_stance, saturated at each joint's peak torque.
// Allocation-free per tick once constructed.

#include <array>
#include <memory>

#include "leggo/control/body_feedback.hpp"
#include "leggo/control/controller_params.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/control/leg_dynamics.hpp"
#include "leggo/control/stance_force_solver.hpp"
#include "leggo/gait/gait_spec.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::control {

struct LegCommandInput {
  trajectory::TipState desired;  ///< body frame
  gait::Signal signal = gait::Signal::Stance;
  double progress = 0.0;         ///< through the signal
};

/// What one leg's tick computed, for logs and tests.
struct LegControl {
  model::JointVector q_des = model::JointVector::Zero();
  model::JointVector qd_des = model::JointVector::Zero();
  model::JointVector qdd_des = model::JointVector::Zero();
  model::JointVector tau_impedance = model::JointVector::Zero();
  model::JointVector tau_id = model::JointVector::Zero();
  model::JointVector tau_stance = model::JointVector::Zero();
  model::JointVector tau = model::JointVector::Zero();  ///< after saturation
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();        ///< measured, FK
  Eigen::Vector3d tip_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d impedance_force = Eigen::Vector3d::Zero();
  model::IkStatus ik = model::IkStatus::Ok;
  int saturated = 0;  ///< joints held at their peak torque this tick
};

class TipController {
 public:
  TipController(const model::RobotModel& robot, const TipControllerParams& params);

  /// One tick for all legs. legs: the kinematics at the measured joints;
  /// qd: measured joint velocities, per leg. `load_share` scales
  /// the weight the stance forces carry (1 walking; ramped while standing up).
  /// `feedback`: the closed loop's body wrench and gravity (the paper's
  /// controller: none, gravity along the body's −z).
  void tick(const std::array<LegCommandInput, model::kNumLegs>& commands,
            const MeasuredLegs& legs, const std::array<model::JointVector, model::kNumLegs>& qd,
            const Eigen::Vector3d& body_acceleration, double load_share = 1.0,
            const BodyWrench& feedback = BodyWrench{});

  const LegControl& leg(int i) const { return legs_[static_cast<std::size_t>(i)]; }
  const StanceForces& stanceForces() const { return stance_; }
  const TipControllerParams& params() const { return params_; }

  /// τ = Jᵀ F for one leg: exposed so that tests can check it by hand.
  static model::JointVector impedanceTorque(const model::LegModel& leg, const model::JointVector& q,
                                            const model::JointVector& qd, const trajectory::TipState& desired,
                                            const ImpedanceParams& gains, Eigen::Vector3d* force = nullptr);
  /// The same from the measured tip position and the Jacobian at the measured joints.
  static model::JointVector impedanceTorque(const Eigen::Matrix3d& jacobian, const Eigen::Vector3d& tip,
                                            const model::JointVector& qd, const trajectory::TipState& desired,
                                            const ImpedanceParams& gains, Eigen::Vector3d* force = nullptr);

 private:
  double stanceWeight(const LegCommandInput& c) const;

  const model::RobotModel& robot_;
  TipControllerParams params_;
  std::array<LegDynamics, model::kNumLegs> dynamics_;
  std::array<LegControl, model::kNumLegs> legs_;
  StanceForces stance_;
};

}  // namespace leggo::control
