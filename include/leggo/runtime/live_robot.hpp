#pragma once
// A robot's controller behind the robot state machine, as the serve loop
// (serve_loop.hpp) and the viewer run it: built from the robot's files
// (config/robot_setup.hpp), starting seated and standing up. Twists wait
// until the robot stands. The plant is whatever answers control(): a
// driver, the drives, or a simulator the caller steps.

#include "leggo/config/robot_setup.hpp"
#include "leggo/control/controller.hpp"
#include "leggo/runtime/robot_state_machine.hpp"

namespace leggo::runtime {

class LiveRobot {
 public:
  explicit LiveRobot(config::RobotSetup setup)
      : setup_(std::move(setup)),
        controller_(setup_.robot, setup_.params, setup_.gaits, setup_.gait),
        machine_(controller_, setup_.robot, setup_.runtime.machine) {
    machine_.requestStand();
  }
  LiveRobot(const LiveRobot&) = delete;
  LiveRobot& operator=(const LiveRobot&) = delete;

  /// One control tick on what the sensors read, with this twist: the command for the plant.
  const plant::JointCommand& control(const plant::PlantState& sensed, const trajectory::Twist& twist) {
    const auto state = machine_.state();
    // Degraded walks on five legs: it takes the twists as Walking does.
    const bool ready = state == RobotState::Standing || state == RobotState::Walking || state == RobotState::Degraded;
    machine_.tick(sensed, ready ? twist : trajectory::Twist{}, command_);
    return command_;
  }

  const RobotStateMachine& machine() const { return machine_; }
  RobotStateMachine& machine() { return machine_; }  ///< serve stops it when its plant falls silent
  const control::BodyEstimate& estimate() const { return controller_.estimate(); }
  const control::Controller& controller() const { return controller_; }
  /// A pose correction (a SLAM's), fused or refused by the controller at time `now` (s, the plant's clock).
  control::CorrectionResult correctPose(const control::PoseCorrection& c, double now) {
    return controller_.correctPose(c, now);
  }
  /// A path to walk (map frame) instead of the twists, and its cancellation.
  control::PathError setPath(std::span<const control::Waypoint> points, double speed, double goal_tolerance) {
    return controller_.setPath(points, speed, goal_tolerance);
  }
  void clearPath() { controller_.clearPath(); }
  double period() const { return controller_.period(); }
  control::ControllerMode mode() const { return controller_.params().mode; }
  const config::RuntimeSettings& runtimeSettings() const { return setup_.runtime; }
  const config::RobotSetup& setup() const { return setup_; }
  const model::RobotModel& robot() const { return setup_.robot; }

 private:
  config::RobotSetup setup_;  // before the members that refer to it
  control::Controller controller_;
  RobotStateMachine machine_;
  plant::JointCommand command_;
};

}  // namespace leggo::runtime
