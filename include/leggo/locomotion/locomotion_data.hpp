#pragma once
// The Locomotion Data: everything of the Locomotion Engine that changes per
// tick — the command and its limit, the twist ramp, the gait clock and each
// leg's tip and swing plan. Made once for a LocomotionModel (it holds no
// reference to it: the engine's functions take both); copying it copies the
// engine's whole state.

#include <array>
#include <string_view>

#include "leggo/gait/gait_generator.hpp"
#include "leggo/locomotion/command_limit.hpp"
#include "leggo/locomotion/locomotion_model.hpp"
#include "leggo/locomotion/smooth_ramp.hpp"
#include "leggo/trajectory/swing_plan.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::locomotion {

struct LegData {
  trajectory::TipState tip;
  bool swinging = false;
  trajectory::SwingPlan plan;
  trajectory::SwingTarget target;
  // Terrain adaptation (adapt_terrain only).
  bool early = false;     ///< down before the clock's touchdown: in stance from where it met the ground
  bool landing = false;   ///< past the clock's touchdown, its contact not yet confirmed (stance meanwhile)
  bool reaching = false;  ///< no contact late_after the clock's touchdown: reaching down, unloaded
  double landing_time = 0.0;  ///< s since the clock's touchdown, while landing
  double ground = 0.0;    ///< m, its last touchdown's height above its nominal foothold (along the vertical)
  double contact_time = 0.0;  ///< s the foot has been told it is down, without a break
  // The stumble reflex (stumble.hpp; adapt_terrain only).
  double raise = 0.0;         ///< m this swing's apex was raised by for its stumbles
  /// Swing progress at the latest stumble (0: none this swing). The rest of
  /// the swing is then a swing of its own, up, across and down, planned over
  /// the progress mapped from [retry_from, 1] to [0, 1].
  double retry_from = 0.0;
  double blocked_time = 0.0;  ///< s the foot has been pushed back against its swing, without a break
  bool stumbled = false;      ///< a stumble was found this tick
  int stumbles = 0;           ///< since the start
  // The ground the elevation map shows (setPerceivedGround; perception only).
  bool perceived = false;         ///< the map knows this leg's next foothold
  double perceived_ground = 0.0;  ///< m, there, as `ground` is measured (along the vertical, less the nominal foothold's)
  double perceived_rise = 0.0;    ///< m, the highest ground on the way there above the higher of its two ends
  bool perceived_changed = false; ///< since this leg's plan was last made
  /// m, engine frame: where the map moves this leg's foothold, off an edge
  /// (setPerceivedShift), and the shift the current target was planned with.
  Eigen::Vector2d perceived_shift = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned_shift = Eigen::Vector2d::Zero();
};

struct LocomotionData {
  /// Standing on the model's nominal footholds, in `initial_gait`. Throws
  /// std::invalid_argument for a gait the model's table does not have.
  LocomotionData(const LocomotionModel& model, std::string_view initial_gait);

  int gait = 0;              ///< index into the model's gait table
  double frequency = 0.0;    ///< Hz, the step frequency asked for (setFrequency)
  /// Hz, the one walked towards: `frequency`, or with adapt_frequency the
  /// lowest in its range at which the latest command needs no scaling down.
  double step_target = 0.0;
  Twist requested;           ///< the latest command
  CommandLimit limit;        ///< how it was limited
  bool limit_valid = false;  ///< limit is for requested, limit_gait and limit.frequency
  int limit_gait = -1;
  double limit_base_frequency = 0.0;  ///< `frequency` when step_target was set

  SmoothRamp<2> linear;      ///< (vx, vy) towards the limited command
  SmoothRamp<1> angular;     ///< ωz
  Twist applied;             ///< the ramp's twist this tick
  Twist applied_rate;        ///< its rate (continuous: the ramp bounds jerk)
  Twist previous;            ///< the ramp's twist at the start of this tick (the last tick's applied)
  Twist previous_rate;       ///< … and its rate

  std::array<LegData, model::kNumLegs> legs;
  std::array<bool, model::kNumLegs> contact{};  ///< each foot's contact as last told (setFoot)
  std::array<Eigen::Vector3d, model::kNumLegs> measured_tip{};  ///< m, body frame, where each foot was measured then
  /// m, the highest step found lately between the feet's grounds
  /// (swing_adaptation.hpp; adapt_terrain only): it raises the swing's apex.
  double step_found = 0.0;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the vertical in the body frame, as last told
  /// The part of the walk plane's slope the body poses to (level frame,
  /// filtered; adapt_terrain only; its normal is the body's z it asks for).
  Eigen::Vector2d posed_gradient = Eigen::Vector2d::Zero();
  std::array<double, model::kNumLegs> plane_height{};  ///< m, that part's height at each nominal foothold
  gait::GaitGenerator generator;
  double startup_remaining = 0.0;   ///< s until the last first-stance leg lifts off
  double startup_stance_time = 0.0; ///< s, a stance at the starting timing
  double startup_scale = 1.0;       ///< on the command until then
  bool standing = true;
  bool steady = false;  ///< this tick's swings need no target update
};

}  // namespace leggo::locomotion
