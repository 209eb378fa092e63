#pragma once
// The Locomotion Engine: the paper's advanced central pattern generator. It
// takes a body twist (and optionally a gait and a step frequency) and yields,
// every control tick, each leg's commanded tip position, velocity and
// acceleration in the body frame together with its gait signal.
//
// Commands are limited to what the robot can do: the twist is scaled down
// (direction kept) until every stance tip speed stays within `speed_margin`
// of the top speed the joint speed limits allow for the gait's duty factor,
// and until every leg reaches — by exact IK inside its joint limits — its
// stance arc stretched by 1/stride_margin and the chord its swing returns
// along. Then it is rate-limited by the acceleration limits, so a step in the
// command is a ramp in tip velocity. The clamp is reported in every output.
//
// Starting and stopping: a standing robot starts its gait clock when a
// non-zero twist arrives; its first swings leave from rest. Until every leg
// that started in stance has lifted off, the command is scaled so that none
// of them walks more than half a stance back from its nominal foothold. On a zero twist
// each leg's next touchdown is its nominal foothold, legs already there stay
// down, and once all six stand at their footholds the clock stops.
//
// Construction allocates (capability analysis per gait); setters and tick()
// do not allocate, throw or log. A tick in which the command, the gait or the
// step frequency changed also recomputes the limit (a few hundred IK calls).

#include <array>
#include <string_view>
#include <vector>

#include "leggo/gait/gait_generator.hpp"
#include "leggo/gait/gait_table.hpp"
#include "leggo/locomotion/locomotion_params.hpp"
#include "leggo/model/capability.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/trajectory/swing_plan.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::locomotion {

using trajectory::TipState;
using trajectory::Twist;

enum class Limiter : unsigned char { None, Workspace, JointSpeed, Invalid };
const char* toString(Limiter l);

struct CommandLimit {
  Twist requested;
  Twist limited;
  Limiter limiter = Limiter::None;  ///< what scaled it down, if anything
  double scale = 1.0;               ///< limited = scale × requested
  /// The largest scale of `requested` the limits allow and which limit sets
  /// it (none: at least 1 is allowed, larger ones unknown); a command along
  /// the same ray needs no new search.
  double boundary = 1.0;
  Limiter binding = Limiter::None;
  bool clamped() const { return limiter != Limiter::None; }
};

struct LegOutput {
  TipState tip;
  gait::Signal signal = gait::Signal::Stance;
  double progress = 0.0;        ///< through the signal
  double swing_progress = 0.0;  ///< through the swing; 0 in stance
};

struct LocomotionOutput {
  std::array<LegOutput, model::kNumLegs> legs;
  Twist applied;       ///< the rate-limited twist this tick moved the stance feet with
  CommandLimit limit;  ///< the latest command and how it was limited
  double frequency = 0.0;
  bool standing = true;
};

class LocomotionEngine {
 public:
  /// `gaits` must outlive the engine. Throws std::invalid_argument for an
  /// unknown initial gait.
  LocomotionEngine(const model::RobotModel& robot, const LocomotionParams& params,
                   const gait::GaitTable& gaits, std::string_view initial_gait);

  void setTwist(const Twist& twist) { requested_ = twist; }
  /// false (and nothing changes) when the table has no such gait.
  bool setGait(std::string_view name);
  /// Clamped to [min_frequency, max_frequency]; reached at frequency_rate.
  void setFrequency(double hz);

  void tick(double dt, LocomotionOutput& out);

  /// The twist the limits allow for a gait and step frequency.
  CommandLimit limitTwist(const Twist& requested, int gait_index, double frequency) const;

  const Eigen::Vector3d& nominalFoothold(int leg) const { return nominal_[static_cast<std::size_t>(leg)]; }
  const trajectory::SwingPlan& swingPlan(int leg) const { return legs_[static_cast<std::size_t>(leg)].plan; }
  const gait::GaitGenerator& gaitGenerator() const { return generator_; }
  const gait::GaitSpec& gait() const { return *gait_; }
  double targetFrequency() const { return frequency_; }
  /// Top stance tip speed the joint speed limits allow for gait i (before the margin).
  double jointSpeedLimit(int gait_index) const { return joint_speed_limit_[static_cast<std::size_t>(gait_index)]; }
  const model::Capability& capability() const { return capability_; }

 private:
  struct Leg {
    TipState tip;
    bool swinging = false;
    trajectory::SwingPlan plan;
    trajectory::SwingTarget target;
  };

  /// Where and how a swing should land: the foothold run back through half a
  /// stance of the twist expected at touchdown. `frozen_position`, if given,
  /// keeps the foothold and only updates the landing velocity.
  trajectory::SwingTarget touchdownTarget(int leg, const gait::LegTiming& timing,
                                          const Eigen::Vector3d* frozen_position) const;
  /// The applied twist and its rate `horizon` seconds ahead if the limited
  /// command stays as it is (the acceleration-limited ramp is deterministic,
  /// and so is the end of the startup scale).
  void predictTwist(double horizon, Twist& twist, Twist& rate) const;
  void updateLeg(int i, double dt, const Twist& twist_rate);
  void rampTwist(const Twist& target, double dt);
  static CommandLimit applyBoundary(CommandLimit limit, double ratio);
  /// Whether every leg can walk this twist in this gait at this frequency (IK checks).
  bool walkable(const Twist& twist, const gait::GaitSpec& gait, double frequency) const;
  /// Scale on the command while the first stances, begun at the nominal
  /// footholds, are still being walked (1 once they all have lifted off).
  double startupScale() const { return startup_remaining_ > 0.0 ? startup_scale_ : 1.0; }
  double computeStartupScale() const;

  const model::RobotModel& robot_;
  LocomotionParams params_;
  const gait::GaitTable& gaits_;
  const gait::GaitSpec* gait_;
  double frequency_;
  model::Capability capability_;
  std::vector<double> joint_speed_limit_;  // per gait, m/s
  std::array<Eigen::Vector3d, model::kNumLegs> nominal_;
  std::array<Leg, model::kNumLegs> legs_;
  gait::GaitGenerator generator_;
  Twist requested_;
  Twist applied_;
  CommandLimit limit_;
  bool limit_valid_ = false;
  int limit_gait_ = -1;
  double limit_frequency_ = 0.0;
  double startup_remaining_ = 0.0;   // s until the last first-stance leg lifts off
  double startup_stance_time_ = 0.0;
  double startup_scale_ = 1.0;
  bool standing_ = true;
  bool steady_ = false;  // this tick's swings need no target update (see tick())
};

}  // namespace leggo::locomotion
