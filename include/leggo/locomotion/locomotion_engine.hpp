#pragma once
// The Locomotion Engine: the paper's advanced central pattern generator. It
// takes a body twist (and optionally a gait and a step frequency) and yields,
// every control tick, each leg's commanded tip position, velocity and
// acceleration in the body frame together with its gait signal.
//
// Its fixed part is the LocomotionModel (footholds, capability, command
// limits), its changing part the LocomotionData; the functions here take
// both: tick(model, data, dt, out).
//
// Commands are limited to what the robot can do (LocomotionModel::limitTwist,
// a table lookup), then moved towards by a ramp with bounded acceleration and
// jerk (smooth_ramp.hpp), so a step in the command is an S-curve in tip
// velocity and every tip trajectory stays C². The clamp is reported in every
// output.
//
// Terrain (adapt_terrain, the closed loop): a foot told it is down during
// its touchdown curve is in stance from there (the rest of its swing is
// dropped, its load comes on); every swing meets its foothold still moving
// down at touchdown_speed (by design the one break in C¹ of a tip's
// trajectory: the ground, or the stance command, stops it there); a foot
// not down when the clock's touchdown
// comes keeps reaching down at reach_speed, unloaded, to reach_depth below
// its planned foothold, until it is; and each leg's next foothold is planned
// at the height (body frame) its last touchdown found the ground. With
// walk_plane_share > 0 the body also poses to the plane fitted through those
// grounds (walk_plane.hpp): the posed_normal it asks of the body feedback is
// the plane's normal, and the footholds' heights leave out the slope posed to.
//
// Climbing (adapt_terrain): each swing's apex rises above swing_height for
// the step found between the feet's grounds (swing_adaptation.hpp), and a
// swing whose foot is pushed back against its way before its touchdown curve
// (stumble.hpp) is replanned from where the foot is, its apex raised by
// stumble_raise: the commanded tip steps back to the measured one (the one
// deliberate jump in a commanded position: it stops pressing into what
// blocked it) and climbs from there. The height the foot was stopped at is
// a step found, so the swings after it rise too.
//
// Starting and stopping: a standing robot starts its gait clock when a
// non-zero twist arrives; its first swings leave from rest. Until every leg
// that started in stance has lifted off, the command is scaled so that none
// of them walks more than half a stance back from its nominal foothold. On a
// zero twist each leg's next touchdown is its nominal foothold, legs already
// there stay down, and once all six stand at their footholds the clock stops.
//
// The setters and tick() do not allocate, throw, log or search.

#include <array>
#include <string_view>

#include "leggo/gait/gait_generator.hpp"
#include "leggo/locomotion/locomotion_data.hpp"
#include "leggo/locomotion/locomotion_model.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::locomotion {

using trajectory::TipState;

struct LegOutput {
  TipState tip;
  gait::Signal signal = gait::Signal::Stance;
  double progress = 0.0;        ///< through the signal
  double swing_progress = 0.0;  ///< through the swing; 0 in stance
  bool stumbled = false;        ///< the stumble reflex found this foot blocked this tick
  int stumbles = 0;             ///< stumbles found on this leg since the start
};

struct LocomotionOutput {
  std::array<LegOutput, model::kNumLegs> legs;
  Twist applied;       ///< the ramped twist this tick moved the stance feet with
  Twist applied_rate;  ///< its rate of change (1/s of each component)
  CommandLimit limit;  ///< the latest command and how it was limited
  double frequency = 0.0;
  bool standing = true;
  /// Where the body's z should point, level frame (walk_plane.hpp; unit):
  /// straight up, or with walk-plane posing the posed plane's normal.
  Eigen::Vector3d posed_normal = Eigen::Vector3d::UnitZ();
  double step_found = 0.0;  ///< m, the step the swings' apex is raised for (swing_adaptation.hpp; 0 without adapt_terrain)
};

void setTwist(LocomotionData& data, const Twist& twist);
/// Whether leg `leg`'s foot is on the ground (the contact detector's
/// verdict) and where it was measured (body frame: the ground's height is
/// where a foot met it, not where it was commanded, which leads it by the
/// swing's tracking error), for adapt_terrain; ignored without it.
void setFoot(LocomotionData& data, int leg, bool contact, const Eigen::Vector3d& measured_tip);
/// What the elevation map shows of leg `leg`'s next foothold (perception;
/// adapt_terrain only): its ground, as a touchdown measures it (m along the
/// vertical, body frame, less the nominal foothold's height), and the
/// highest ground on the swing's way above the higher of its two ends. A
/// foothold is then planned at the ground seen rather than the ground last
/// found, and the apex clears the rise as it clears a step found. `known`
/// false: the map has nothing there (blind, as before). A change of more
/// than two centimetres replans a swing not yet descending.
void setPerceivedGround(LocomotionData& data, int leg, bool known, double ground, double rise);
/// How far the elevation map moves leg `leg`'s next foothold from where the
/// gait puts it (m, engine frame x and y; perception, adapt_terrain only): off
/// an edge it would stand on. Zero: the gait's foothold. Like the ground
/// seen, a change of more than two centimetres replans a swing not yet
/// descending; a descending swing keeps the foothold it was planned to.
void setPerceivedShift(LocomotionData& data, int leg, const Eigen::Vector2d& shift);
/// The vertical, body frame (a unit vector; the state estimate's), so that a
/// ground height found at touchdown is along gravity, not the body's z: a
/// body rolled at one foot's touchdown would otherwise plan that foot's
/// next foothold lower than the level ground is. Ignored without adapt_terrain.
void setVertical(LocomotionData& data, const Eigen::Vector3d& up);
/// false (and nothing changes) for an index outside the gait table.
bool setGait(const LocomotionModel& model, LocomotionData& data, int gait_index);
/// By name (looks it up: for configuration, not the tick).
bool setGait(const LocomotionModel& model, LocomotionData& data, std::string_view name);
/// Clamped to [min_frequency, max_frequency]; reached at frequency_rate.
void setFrequency(const LocomotionModel& model, LocomotionData& data, double hz);

void tick(const LocomotionModel& model, LocomotionData& data, double dt, LocomotionOutput& out);

}  // namespace leggo::locomotion
