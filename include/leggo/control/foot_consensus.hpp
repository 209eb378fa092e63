#pragma once
// Which stance feet agree on the body's velocity. Shared by both state
// estimators (state_estimator.hpp, invariant_ekf.hpp).
//
// Each filter gates a foot's correction against its own prediction, one
// foot after another; a foot that slips within that gate moves the
// estimate, and the feet corrected after it are then judged against a
// moved estimate. This test comes first and judges every foot against the
// others, as they all read this tick: a foot still on the ground measures
// the body velocity every other one does. With three feet or more, the
// median of their readings (each axis) stands for them even with one
// slipping; a foot whose reading lies beyond the gate from it (its squared
// Mahalanobis length, the median's own spread taken as one foot's) is out
// this tick. With fewer, nothing is refused here.
//
// Core layer: no allocation, header-only.

#include <Eigen/Core>
#include <array>

#include "leggo/control/contact_detector.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

struct FootVote {
  bool candidate = false;  ///< in contact, settled: it reads the body velocity this tick
  double weight = 1.0;     ///< its reading's variance is noise² / weight (the contact probability)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s, world: the body velocity it reads
  Eigen::Vector3d rolling = Eigen::Vector3d::Zero();   ///< m/s, world: its centre's, as a round foot rolls
  bool agrees = true;                                  ///< output: within the gate of the others
};
using FootVotes = std::array<FootVote, model::kNumLegs>;

/// Marks each candidate foot agrees or not; `noise` is one reading's
/// standard deviation (m/s) at weight 1, `gate` the squared length refused.
/// Returns the feet refused.
inline int voteOnVelocity(FootVotes& votes, double noise, double gate) {
  std::array<double, model::kNumLegs> axis{};
  int n = 0;
  for (FootVote& v : votes) {
    v.agrees = true;
    if (v.candidate) ++n;
  }
  if (n < 3) return 0;
  Eigen::Vector3d median;
  for (Eigen::Index a = 0; a < 3; ++a) {
    std::size_t m = 0;
    for (const FootVote& v : votes) {
      if (!v.candidate) continue;
      // Insertion into the sorted readings so far (six at most).
      std::size_t k = m++;
      for (; k > 0 && axis[k - 1] > v.velocity(a); --k) axis[k] = axis[k - 1];
      axis[k] = v.velocity(a);
    }
    const std::size_t half = m / 2;
    median(a) = m % 2 == 1 ? axis[half] : 0.5 * (axis[half - 1] + axis[half]);
  }
  int refused = 0;
  for (FootVote& v : votes) {
    if (!v.candidate) continue;
    // The reading's variance and the median's, taken as one foot's.
    const double variance = 2.0 * noise * noise / v.weight;
    v.agrees = (v.velocity - median).squaredNorm() / variance <= gate;
    if (!v.agrees) ++refused;
  }
  return refused;
}

/// What each foot reads this tick, before any correction, as both filters
/// take it: a foot in contact (the detector's probability above one half)
/// for longer than `settle_time` (`stance_time` is the filter's, not yet
/// advanced this tick) is a candidate weighted by that probability; its
/// centre's rolling velocity ω_foot × (radius · up) (up standing in for the
/// unknown ground normal), and the body velocity it reads,
/// v_roll − R (ω × r + J q̇), with R the filter's attitude and ω its
/// bias-corrected rate. A foot whose estimated ground force leans from the
/// vertical by more than `slip_ratio` (its horizontal part over its
/// vertical, world frame) is no candidate: it pushes sideways harder than a
/// standing foot does and may be sliding, as the feet behind a front foot
/// caught on a riser slide back while the body cannot follow
/// (docs/design/state-estimation.md); it anchors again where it stands once
/// it leans less. Then the vote; returns the feet refused.
inline int readFeet(const model::RobotModel& robot, const std::array<double, model::kNumLegs>& stance_time,
                    double settle_time, double dt, const plant::PlantState& state, const MeasuredLegs& legs,
                    const LegContacts& contacts, const Eigen::Matrix3d& r, const Eigen::Vector3d& omega,
                    double noise, double gate, double slip_ratio, FootVotes& votes) {
  for (std::size_t i = 0; i < votes.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(3 * i);
    const bool in_contact = contacts[i].probability > 0.5;
    FootVote& v = votes[i];
    const Eigen::Vector3d force = r * contacts[i].force;
    const bool leaning = !(force.head<2>().norm() <= slip_ratio * force.z());
    v.candidate = in_contact && stance_time[i] + dt > settle_time && !leaning;
    v.weight = contacts[i].probability;
    if (!v.candidate) continue;
    const model::JointVector q = state.q.segment<3>(j), qd = state.qd.segment<3>(j);
    v.rolling = (r * (omega + model::tibiaAngularVelocity(robot.legs[i], q, qd)))
                    .cross(Eigen::Vector3d(0.0, 0.0, robot.foot_radius));
    v.velocity = v.rolling - r * (omega.cross(legs[i].tip) + legs[i].jacobian * qd);
  }
  return voteOnVelocity(votes, noise, gate);
}

}  // namespace leggo::control
