#include "leggo/control/contact_detector.hpp"
#include "leggo/model/math.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace leggo::control {

ContactDetectorModel::ContactDetectorModel(const model::RobotModel& robot, const ContactDetectorParams& params,
                                           double dt)
    : robot_(robot),
      params_(params),
      dt_(dt),
      // The exact discrete first-order low-pass at the filter's cut-off.
      gain_(model::lowPassGain(params.torque_filter, dt)) {
  for (std::size_t i = 0; i < dynamics_.size(); ++i)
    dynamics_[i] = LegDynamics(robot.legs[i], Eigen::Vector3d(0.0, 0.0, -model::kGravity));
}

ContactDetectorData::ContactDetectorData(const ContactDetectorModel& /*model*/) {
  for (std::size_t i = 0; i < last_qd.size(); ++i) {
    last_qd[i].setZero();
    external[i].setZero();
  }
}

void detectContacts(const ContactDetectorModel& model, ContactDetectorData& data, const plant::PlantState& state,
                    const MeasuredLegs& legs, const std::array<gait::Signal, model::kNumLegs>& phase) {
  const ContactDetectorParams& p = model.params();
  const double armature = model.robot().actuator.armature;
  const Eigen::Vector3d up = state.imu.orientation.inverse() * Eigen::Vector3d::UnitZ();
  // The force's likelihood of contact: a logistic across the hysteresis band.
  const double mid = 0.5 * (p.touchdown_force + p.liftoff_force);
  const double spread = 0.25 * (p.touchdown_force - p.liftoff_force);
  for (std::size_t i = 0; i < data.legs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(3 * i);
    const model::JointVector q = state.q.segment<3>(k);
    const model::JointVector qd = state.qd.segment<3>(k);
    const model::JointVector tau = state.tau.segment<3>(k);
    const model::JointVector qdd = data.primed ? model::JointVector((qd - data.last_qd[i]) / model.dt())
                                               : model::JointVector::Zero();
    data.last_qd[i] = qd;
    model::JointVector id;
    model.dynamics(i).torques(q, qd, qdd, id);
    // What the drive spends on the joints' friction reaches neither the links nor the ground.
    const model::JointVector friction =
        p.joint_coulomb * (qd / p.friction_speed).array().tanh().matrix() + p.joint_viscous * qd;
    const model::JointVector raw = id + armature * qdd + friction - tau;
    data.external[i] += model.filterGain() * (raw - data.external[i]);
    // F = J⁻ᵀ (Jᵀ F); a singular leg (straight) gives no estimate this tick.
    const Eigen::Matrix3d jt = legs[i].jacobian.transpose();
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(jt);
    if (!(std::abs(lu.determinant()) > 1e-9)) continue;
    LegContact& c = data.legs[i];
    c.force = lu.solve(data.external[i]);
    c.normal = c.force.dot(up);
    if (c.contact && c.normal < p.liftoff_force) c.contact = false;
    if (!c.contact && c.normal > p.touchdown_force) c.contact = true;
    const double likelihood = 1.0 / (1.0 + std::exp(-(c.normal - mid) / spread));
    const double prior = phase[i] == gait::Signal::Stance ? p.phase_prior : 1.0 - p.phase_prior;
    c.probability = likelihood * prior / (likelihood * prior + (1.0 - likelihood) * (1.0 - prior));
  }
  data.primed = true;
}

}  // namespace leggo::control
