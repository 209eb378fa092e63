#pragma once
// The robot's states around the controller:
//   Idle -> StandingUp -> Standing <-> Walking,  Standing -> SittingDown -> Idle,
//   and EStop from anywhere (joints in a damping mode) until reset().
// Degraded: from Standing or Walking once the controller has parked a failed
// leg (control/leg_health.hpp): walking on five legs, until an EStop and a
// reset. It does not sit down (the crouch needs six feet): a sit request in
// Degraded is refused.
// Standing up and sitting down move the body straight up or down over the
// nominal footholds: the feet keep their body-frame x and y, so they do not
// slide, and the stance forces carry the robot's weight throughout. Safety: a
// body tilt beyond `max_tilt` or a joint beyond its range by `joint_margin`
// stops the robot (EStop) and says why. tick() allocates nothing.

#include <string_view>

#include "leggo/control/controller.hpp"
#include "leggo/plant/plant_state.hpp"
#include "leggo/config/runtime_params.hpp"

namespace leggo::runtime {

enum class RobotState : unsigned char { Idle, StandingUp, Standing, Walking, SittingDown, Degraded, EStop };
const char* toString(RobotState s);

/// The joint posture of sitting: each foot under its nominal foothold, the
/// body `sit_height` above the ground (where a plant starts, and a robot
/// that sits down ends).
plant::JointVector sittingPosture(const model::RobotModel& robot, double sit_height);


class RobotStateMachine {
 public:
  RobotStateMachine(control::Controller& controller, const model::RobotModel& robot, const StateMachineParams& params);

  void requestStand();  ///< from Idle
  void requestSit();    ///< from Standing
  void estop(const char* reason);
  void reset();         ///< EStop -> Idle

  /// One control tick: the command for the plant given the guarded twist.
  void tick(const plant::PlantState& state, const trajectory::Twist& twist, plant::JointCommand& out);

  RobotState state() const { return state_; }
  const char* stopReason() const { return reason_; }
  /// The joint posture of sitting (for a plant that starts there).
  plant::JointVector sittingPosture() const;

 private:
  void crouch(const plant::PlantState& state, double height, double load_share, plant::JointCommand& out);
  bool unsafe(const plant::PlantState& state);

  control::Controller& controller_;
  const model::RobotModel& robot_;
  StateMachineParams params_;
  RobotState state_ = RobotState::Idle;
  double phase_ = 0.0;  // 0 → 1 through a transition
  const char* reason_ = "";
  std::array<control::LegCommandInput, model::kNumLegs> commands_{};
  std::array<model::JointVector, model::kNumLegs> qd_;
};

}  // namespace leggo::runtime
