#pragma once
// Touchdown and liftoff without foot sensors: each foot's ground force
// estimated from the measured SEA torques against the leg's own dynamics,
//     Jᵀ F = M(q) q̈ + C(q, q̇) q̇ + G(q) + J_a q̈ + τ_f(q̇) − τ_meas,
// (the recursive Newton–Euler inverse dynamics of the leg's links, the description's
// armature J_a, q̈ from successive measured velocities, the joints' nominal
// friction τ_f = c·tanh(q̇/v_s) + b·q̇), low-pass filtered,
// F = J⁻ᵀ(…), and its component along "up" (from the IMU's attitude) compared
// with two thresholds (hysteresis): above `touchdown_force` a foot is in
// contact, below `liftoff_force` it is not. A contact probability fuses that
// force's likelihood with the gait phase (the prior a stance or swing phase
// gives). Core layer: no MuJoCo, no I/O.
//
// Model and Data: the parameters, the robot and its legs' dynamics are the
// model; the filters and states the data.
// detectContacts() allocates, throws and logs nothing.

#include <array>

#include "leggo/control/leg_dynamics.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/gait/gait_spec.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

struct ContactDetectorParams {
  // From config/controller.yaml's contact_detector section (no defaults here).
  double torque_filter = 0.0;    ///< Hz, low-pass on the external joint torque estimate
  double touchdown_force = 0.0;  ///< N along up: above it, a foot is in contact
  double liftoff_force = 0.0;    ///< N along up: below it, a foot is not (below touchdown_force)
  double phase_prior = 0.0;      ///< (0.5, 1): contact probability a stance phase alone gives (swing: 1 − it)
  double joint_coulomb = 0.0;    ///< N·m, the joints' nominal Coulomb friction c
  double joint_viscous = 0.0;    ///< N·m·s/rad, their nominal viscous friction b
  double friction_speed = 0.0;   ///< rad/s, v_s: below it the Coulomb term fades (velocity noise has no sign)
};

struct LegContact {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N, estimated ground force on the foot, body frame
  double normal = 0.0;       ///< N, its component along up
  double probability = 0.0;  ///< of contact, force and gait phase fused
  bool contact = false;      ///< the force's verdict, with hysteresis
};

using LegContacts = std::array<LegContact, model::kNumLegs>;

class ContactDetectorModel {
 public:
  /// `robot` must outlive the model; `dt` is the control period, s.
  ContactDetectorModel(const model::RobotModel& robot, const ContactDetectorParams& params, double dt);
  const model::RobotModel& robot() const { return robot_; }
  const ContactDetectorParams& params() const { return params_; }
  double dt() const { return dt_; }
  double filterGain() const { return gain_; }  ///< per tick, of the first-order low-pass
  const LegDynamics& dynamics(std::size_t leg) const { return dynamics_[leg]; }

 private:
  const model::RobotModel& robot_;
  std::array<LegDynamics, model::kNumLegs> dynamics_;
  ContactDetectorParams params_;
  double dt_;
  double gain_;
};

struct ContactDetectorData {
  explicit ContactDetectorData(const ContactDetectorModel& model);
  std::array<model::JointVector, model::kNumLegs> last_qd;
  std::array<model::JointVector, model::kNumLegs> external;  ///< filtered Jᵀ F, N·m
  bool primed = false;  ///< a previous velocity is at hand
  LegContacts legs;
};

/// One tick: the measured state, the legs' kinematics at it and each leg's
/// gait signal (the prior).
void detectContacts(const ContactDetectorModel& model, ContactDetectorData& data, const plant::PlantState& state,
                    const MeasuredLegs& legs, const std::array<gait::Signal, model::kNumLegs>& phase);

}  // namespace leggo::control
