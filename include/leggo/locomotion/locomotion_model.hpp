#pragma once
// The Locomotion Model: what is fixed for a robot, its gait table and the
// engine's parameters, computed once — the nominal footholds, the workspace
// and joint-speed capability, and per gait the limits on a commanded twist.
// The Locomotion Data (locomotion_data.hpp) holds what changes per tick; the
// engine's functions (locomotion_engine.hpp) take both, like Pinocchio's
// rnea(model, data, …) or MuJoCo's mj_step(m, d).
//
// Command limits. A twist is scaled down (direction kept) until
//  - joint speed: every stance tip speed stays within the top speed at
//    which a straight step at the step frequency — its stance and the
//    engine's own swing, lift included — asks no joint for more than
//    `speed_margin` of its envelope (joint_speed_envelope.hpp; the margin
//    leaves the rest for the body's sway and the tracking error). The lift's
//    speed grows with the frequency, the stride's with the speed, so the top
//    speed falls as the frequency rises; it is tabulated per gait at
//    kJointTableSize frequencies and interpolated, and
//  - workspace: every leg reaches — by exact IK inside its joint limits — its
//    stance arc stretched by 1/stride_margin and the chord its swing returns
//    along (walkable()).
// The workspace limit needs a search, so it is tabulated at construction: per
// gait, the largest walkable speed in each direction of (vx, vy, ωz·R), R the
// largest foothold radius, at a reference step frequency, in a
// DirectionTable looked up conservatively. The frequency needs no table axis:
// a twist k·v at frequency k·f walks exactly the same stance arcs and swing
// paths as v at f (stance length and swing shape depend on v/f only), so the
// walkable speed is proportional to the frequency.
//
// Construction allocates and takes about 75 ms per gait (Release, here);
// limitTwist() is constant time and allocation-free (it runs in the tick);
// searchLimit() is the exact bisection, for tests and tools.

#include <array>
#include <string_view>
#include <vector>

#include "leggo/gait/gait_table.hpp"
#include "leggo/locomotion/command_limit.hpp"
#include "leggo/locomotion/direction_table.hpp"
#include "leggo/locomotion/locomotion_params.hpp"
#include "leggo/model/capability.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::locomotion {

class LocomotionModel {
 public:
  /// `robot` and `gaits` must outlive the model.
  LocomotionModel(const model::RobotModel& robot, const LocomotionParams& params, const gait::GaitTable& gaits);

  const model::RobotModel& robot() const { return robot_; }
  const LocomotionParams& params() const { return params_; }
  const gait::GaitTable& gaits() const { return gaits_; }
  int gaitCount() const { return static_cast<int>(gaits_.gaits.size()); }
  /// −1 for a name not in the table (a search: not for the tick).
  int gaitIndex(std::string_view name) const { return gaits_.indexOf(gaits_.find(name)); }
  const gait::GaitSpec& gait(int index) const { return gaits_.gaits[static_cast<std::size_t>(index)]; }

  const Eigen::Vector3d& nominalFoothold(int leg) const { return nominal_[static_cast<std::size_t>(leg)]; }
  /// m: the body's height above the ground on the nominal footholds.
  double stanceHeight() const { return stance_height_; }
  const model::Capability& capability() const { return capability_; }
  /// m/s: the top stance tip speed the joints' envelope allows gait i at
  /// step frequency f, `speed_margin` applied — interpolated in a table over
  /// [min_frequency, max_frequency] (constant time, allocation-free).
  double jointSpeedLimit(int gait_index, double frequency) const;
  /// The largest joint speed over its envelope (joint_speed_envelope.hpp)
  /// that a straight step at `speed` (m/s) and `frequency` (Hz) asks of any
  /// joint of any leg: its stance, and the engine's own swing with its lift.
  /// What the table is made of (an IK search: not for the tick).
  double jointSpeedRatio(int gait_index, double frequency, double speed) const;
  /// m: the radius that puts ωz on the scale of tip speed in the limit table.
  double turnRadius() const { return turn_radius_; }

  /// The twist the limits allow for a gait and step frequency (tabulated
  /// workspace limit; constant time, allocation-free).
  CommandLimit limitTwist(const Twist& requested, int gait_index, double frequency) const;
  /// The same limits with the workspace boundary found by bisection (to
  /// 0.2 %) of walkable(): the reference the table is checked against.
  CommandLimit searchLimit(const Twist& requested, int gait_index, double frequency) const;
  /// m/s: the fastest straight walk the limits allow gait i at `frequency` (constant time).
  double straightSpeedLimit(int gait_index, double frequency) const;
  struct TopSpeed {
    double speed = 0.0;
    double frequency = 0.0;
  };
  /// The fastest straight walk (m/s) the limits allow gait i and the step
  /// frequency (Hz) it needs: the joints' bound falls with the frequency,
  /// the workspace's grows with it, and the top speed is where they meet
  /// (a scan over the frequency range: not for the tick).
  TopSpeed topSpeed(int gait_index) const;
  /// What this controller walks straight ahead in gait i: topSpeed() when it
  /// adapts its step frequency (the closed loop), else the limit at
  /// `frequency`, the one it keeps (not for the tick).
  TopSpeed walkableTopSpeed(int gait_index, double frequency) const;
  /// Whether every leg can walk this twist in this gait at this frequency (IK checks).
  bool walkable(const Twist& twist, int gait_index, double frequency) const;

  /// Step frequency (Hz) at which the workspace table is computed.
  static constexpr double kTableFrequency = 1.0;
  /// Cells around the table's longitude; half as many in latitude.
  static constexpr int kTableCells = 36;
  /// Step frequencies of the joint-speed table, evenly over the controller's range.
  static constexpr int kJointTableSize = 24;

 private:
  struct GaitLimits {
    std::array<double, kJointTableSize> joint_speed{};  // m/s, top stance tip speed at each table frequency
    DirectionTable workspace;   // m/s in (vx, vy, ωz·R) at kTableFrequency
  };
  /// Joint-speed boundary of `requested` (scale) and the result skeleton.
  CommandLimit jointSpeedBound(const Twist& requested, int gait_index, double frequency) const;
  /// Table frequency k, Hz.
  double jointTableFrequency(int k) const;
  bool legWalkable(const Twist& twist, int gait_index, double frequency, int leg) const;
  /// The largest walkable speed along unit direction u of (vx, vy, ωz·R);
  /// `binding_leg` is tried first and set to the leg that binds.
  double walkableSpeed(const Eigen::Vector3d& u, int gait_index, double hint, int& binding_leg) const;
  Twist twistAlong(const Eigen::Vector3d& u, double speed) const;

  const model::RobotModel& robot_;
  LocomotionParams params_;
  const gait::GaitTable& gaits_;
  std::array<Eigen::Vector3d, model::kNumLegs> nominal_;
  model::Capability capability_;
  model::JointSpeedEnvelope envelope_;
  double turn_radius_ = 0.0;
  double stance_height_ = 0.0;
  std::vector<GaitLimits> limits_;
};

}  // namespace leggo::locomotion
