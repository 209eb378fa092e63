#pragma once
// Simulated Bruce for the interactive subcommands (serve, view): a
// scenario's robot, controller and simulator behind the robot state machine,
// starting seated and standing up. Twists wait until the robot stands.

#include "leggo/control/controller.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/sim/scenario.hpp"

namespace leggo::app {

class LiveRobot {
 public:
  /// Throws config::ConfigError for a scenario that does not load.
  explicit LiveRobot(const sim::Scenario& scenario)
      : setup_(sim::loadScenarioSetup(scenario)),
        controller_(setup_.robot, setup_.params, setup_.gaits, scenario.gait),
        sim_(setup_.robot, scenario.terrain, setup_.sim),
        machine_(controller_, setup_.robot, setup_.runtime.machine) {
    sim_.reset(machine_.sittingPosture());
    sim_.setFaults(scenario.faults);  // at the scenario's times: simulated time from the start, standing up included
    machine_.requestStand();
  }
  LiveRobot(const LiveRobot&) = delete;
  LiveRobot& operator=(const LiveRobot&) = delete;

  /// One control tick with this twist; returns what the sensors read for it.
  const plant::PlantState& tick(const trajectory::Twist& twist) {
    const plant::PlantState& sensed = sim_.sense();
    const auto state = machine_.state();
    // Degraded walks on five legs: it takes the twists as Walking does.
    const bool ready = state == runtime::RobotState::Standing || state == runtime::RobotState::Walking ||
                       state == runtime::RobotState::Degraded;
    machine_.tick(sensed, ready ? twist : trajectory::Twist{}, command_);
    sim_.step(command_);
    return sensed;
  }

  const sim::Simulator& simulator() const { return sim_; }
  sim::Simulator& simulator() { return sim_; }  ///< the viewer renders from its (mutable) MuJoCo data
  const runtime::RobotStateMachine& machine() const { return machine_; }
  const control::BodyEstimate& estimate() const { return controller_.estimate(); }
  const control::Controller& controller() const { return controller_; }
  double period() const { return controller_.period(); }
  control::ControllerMode mode() const { return controller_.params().mode; }
  const config::RuntimeSettings& runtimeSettings() const { return setup_.runtime; }
  const model::RobotModel& robot() const { return setup_.robot; }

 private:
  sim::ScenarioSetup setup_;  // before the members that refer to it
  control::Controller controller_;
  sim::Simulator sim_;
  runtime::RobotStateMachine machine_;
  plant::JointCommand command_;
};

}  // namespace leggo::app
