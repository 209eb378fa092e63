// The contact detector on synthetic measurements with known contacts: a leg
// moving along a known joint trajectory (analytic q, q̇, q̈) whose measured
// torques are its links' inverse dynamics (KDL's solver: the detector runs
// its own) plus the armature, plus the joints' friction (Coulomb as a sign,
// the way MuJoCo's frictionloss holds it, and viscous), minus Jᵀ F for a
// foot force F that is switched on and off. The estimated force must settle
// on F, contact must follow it with the hysteresis, within the filter's lag,
// and the gait phase must move the probability as a prior does.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/contact_detector.hpp"
#include "leggo/control/kdl_leg_dynamics.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"

namespace leggo::control {
namespace {

constexpr double kDt = 1.0 / 800.0;

struct Synthetic {
  // Joint trajectory of every leg: the nominal stance posture plus a slow
  // sinusoid, so that inertial and Coriolis terms are not zero.
  model::JointVector q0;
  model::JointVector at(double t, model::JointVector& qd, model::JointVector& qdd) const {
    const model::JointVector amp(0.15, 0.1, 0.12);
    const double w = 2.0 * std::numbers::pi * 1.3;
    qd = amp * w * std::cos(w * t);
    qdd = -amp * w * w * std::sin(w * t);
    return q0 + amp * std::sin(w * t);
  }
};

struct Recovered {
  double worst_in_contact = 0.0, worst_in_air = 0.0;  ///< N, |F̂ − F| once settled
  double on_at = -1.0, off_at = -1.0;                   ///< s, the detector's touchdown and liftoff
  std::size_t allocations = 0;
};

const Eigen::Vector3d kLoad(8.0, -5.0, 150.0);  // N, ground on foot, body frame: mostly up

// Leg 2 (RL) carries kLoad in [0.5, 1.3) s; the detector with `params`
// watches all six legs, whose joints have the friction `coulomb`, `viscous`.
Recovered recover(const ContactDetectorParams& params, double coulomb, double viscous) {
  const auto& robot = test::bruce();
  const ContactDetectorModel model(robot, params, kDt);
  ContactDetectorData data(model);
  std::array<Synthetic, 6> legs;
  // The measured torques come from KDL's solver, not the detector's own.
  std::array<std::unique_ptr<KdlLegDynamics>, 6> id;
  for (std::size_t i = 0; i < 6; ++i) {
    legs[i].q0 = model::inverseKinematics(robot.legs[i], robot.legs[i].nominal_foothold).q;
    id[i] = std::make_unique<KdlLegDynamics>(robot.legs[i], Eigen::Vector3d(0, 0, -model::kGravity));
  }
  std::array<gait::Signal, 6> phase{};
  plant::PlantState state;
  Recovered r;
  MeasuredLegs kinematics;
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k < 1600; ++k) {
    const double t = k * kDt;
    const bool loaded = t >= 0.5 && t < 1.3;
    // Where a joint reverses, Coulomb friction has no one value (it holds the
    // joint at whatever the drive gives up to its limit): not scored there.
    bool reversing = false;
    for (std::size_t i = 0; i < 6; ++i) {
      model::JointVector qd, qdd, tau;
      const model::JointVector q = legs[i].at(t, qd, qdd);
      if (!id[i]->torques(q, qd, qdd, tau)) ADD_FAILURE() << "KDL's solver failed at t = " << t;
      tau += robot.actuator.armature * qdd;
      for (Eigen::Index j = 0; j < 3; ++j) {
        tau[j] += coulomb * (qd[j] > 0.0 ? 1.0 : -1.0) + viscous * qd[j];
        reversing = reversing || std::abs(qd[j]) < 5.0 * params.friction_speed;
      }
      if (i == 2 && loaded) tau -= model::tipJacobian(robot.legs[i], q).transpose() * kLoad;
      state.q.segment<3>(static_cast<Eigen::Index>(3 * i)) = q;
      state.qd.segment<3>(static_cast<Eigen::Index>(3 * i)) = qd;
      state.tau.segment<3>(static_cast<Eigen::Index>(3 * i)) = tau;
    }
    state.time = t;
    measureLegs(robot, state.q, kinematics);
    detectContacts(model, data, state, kinematics, phase);
    const LegContact& c = data.legs[2];
    if (c.contact && r.on_at < 0.0) r.on_at = t;
    if (!c.contact && r.on_at > 0.0 && r.off_at < 0.0) r.off_at = t;
    // Settled (five filter time constants after each switch).
    const double settle = 5.0 / (2.0 * std::numbers::pi * params.torque_filter);
    if (reversing) continue;
    if (loaded && t > 0.5 + settle) r.worst_in_contact = std::max(r.worst_in_contact, (c.force - kLoad).norm());
    if (t > 0.1 && !(t >= 0.5 && t < 1.3 + settle))
      for (std::size_t i : {0u, 1u, 2u, 3u, 4u, 5u})
        r.worst_in_air = std::max(r.worst_in_air, data.legs[i].force.norm());
  }
  r.allocations = counter.count();
  return r;
}

TEST(ContactDetector, RecoversAKnownFootForceAndSwitchesWithHysteresis) {
  const ContactDetectorParams& params = test::controllerConfig().contact;
  // The joints' friction as the shipped detector assumes it.
  const Recovered r = recover(params, params.joint_coulomb, params.joint_viscous);
  EXPECT_EQ(r.allocations, 0u);
  // The force: F back from Jᵀ F to well under a newton; none where there is none
  // (the finite-difference q̈ against the analytic one costs a little).
  EXPECT_LT(r.worst_in_contact, 1.0);
  EXPECT_LT(r.worst_in_air, 1.0);
  // Touchdown when the filtered normal force crosses touchdown_force, liftoff
  // below liftoff_force: for a first-order filter after a step to n = 150 N
  // the crossings are at τ ln(n/(n − touchdown_force)) and τ ln(n/liftoff_force).
  const double tau_f = 1.0 / (2.0 * std::numbers::pi * params.torque_filter);
  const double n = kLoad.z();
  ASSERT_GT(r.on_at, 0.0);
  ASSERT_GT(r.off_at, 0.0);
  EXPECT_NEAR(r.on_at - 0.5, tau_f * std::log(n / (n - params.touchdown_force)), 2.5 * kDt);
  EXPECT_NEAR(r.off_at - 1.3, tau_f * std::log(n / params.liftoff_force), 2.5 * kDt);
}

// A detector that leaves the friction out reads it as a force on the foot
// (what it did before: a few newtons, switching with the joints' motion).
TEST(ContactDetector, TheJointsFrictionIsNotTakenForAFootForce) {
  ContactDetectorParams params = test::controllerConfig().contact;
  ASSERT_GT(params.joint_coulomb, 0.0);
  const double coulomb = params.joint_coulomb, viscous = params.joint_viscous;
  params.joint_coulomb = 0.0;
  params.joint_viscous = 0.0;
  EXPECT_GT(recover(params, coulomb, viscous).worst_in_air, 2.0);
  // And the friction the detector assumes is what it takes off: none there, none taken.
  const ContactDetectorParams& shipped = test::controllerConfig().contact;
  EXPECT_GT(recover(shipped, 0.0, 0.0).worst_in_air, 2.0);
}

TEST(ContactDetector, TheGaitPhaseActsAsAPrior) {
  const auto& robot = test::bruce();
  ContactDetectorParams params = test::controllerConfig().contact;
  const ContactDetectorModel model(robot, params, kDt);
  ContactDetectorData stance_data(model), swing_data(model);
  plant::PlantState state;
  for (std::size_t i = 0; i < 6; ++i) {
    state.q.segment<3>(static_cast<Eigen::Index>(3 * i)) =
        model::inverseKinematics(robot.legs[i], robot.legs[i].nominal_foothold).q;
  }
  // No torque at all: each leg's weight shows as a small upward "force";
  // the middle of the hysteresis band is what matters, so set the measured
  // torques to give exactly that normal force on every foot.
  std::array<gait::Signal, 6> stance{}, swing{};
  swing.fill(gait::Signal::Midswing);
  const double mid = 0.5 * (params.touchdown_force + params.liftoff_force);
  for (std::size_t i = 0; i < 6; ++i) {
    KdlLegDynamics id(robot.legs[i], Eigen::Vector3d(0, 0, -model::kGravity));
    model::JointVector g;
    const model::JointVector q = state.q.segment<3>(static_cast<Eigen::Index>(3 * i));
    ASSERT_TRUE(id.torques(q, model::JointVector::Zero(), model::JointVector::Zero(), g));
    state.tau.segment<3>(static_cast<Eigen::Index>(3 * i)) =
        g - model::tipJacobian(robot.legs[i], q).transpose() * Eigen::Vector3d(0, 0, mid);
  }
  MeasuredLegs legs;
  measureLegs(robot, state.q, legs);
  for (int k = 0; k < 400; ++k) {
    detectContacts(model, stance_data, state, legs, stance);
    detectContacts(model, swing_data, state, legs, swing);
  }
  // At the middle of the band the force says 50/50: the posterior is the prior.
  EXPECT_NEAR(stance_data.legs[0].probability, params.phase_prior, 1e-3);
  EXPECT_NEAR(swing_data.legs[0].probability, 1.0 - params.phase_prior, 1e-3);
}

}  // namespace
}  // namespace leggo::control
