#pragma once
// Whether the robot stands still — every foot settled on the ground and
// every joint still — so that its gyro reads nothing but its bias. Shared
// by both state estimators (state_estimator.hpp, invariant_ekf.hpp).
//
// Encoder velocities jump by a count per tick: only their average tells
// still from slow; and still for a while, as a moving leg's averaged speed
// also passes zero, briefly, when it turns back.

#include <array>

#include "leggo/control/contact_detector.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

struct Stillness {
  plant::JointVector mean_qd = plant::JointVector::Zero();  ///< rad/s, joint speeds averaged (first order)
  double still_time = 0.0;                                   ///< s the robot has stood still
};

/// One tick: averages the joint speeds over `averaging` s and counts how
/// long every foot has been down past `settle_time` (`stance_time`, as the
/// estimator keeps it) with every averaged speed below `still_speed`.
inline void updateStillness(Stillness& s, const plant::JointVector& qd, const LegContacts& contacts,
                            const std::array<double, model::kNumLegs>& stance_time, double settle_time,
                            double still_speed, double averaging, double dt) {
  s.mean_qd += (dt / averaging) * (qd - s.mean_qd);
  bool still = s.mean_qd.cwiseAbs().maxCoeff() < still_speed;
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (!(contacts[i].probability > 0.5) || stance_time[i] <= settle_time) still = false;
  s.still_time = still ? s.still_time + dt : 0.0;
}

}  // namespace leggo::control
