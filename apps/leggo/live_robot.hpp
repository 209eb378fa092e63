#pragma once
// Bruce's controller for the interactive subcommands (serve, view): a
// scenario's robot and controller behind the robot state machine, starting
// seated and standing up. Twists wait until the robot stands. The plant is
// either the scenario's simulator, in this process (`Plant::Simulated`), or
// whatever answers on the other side of control() — a driver process over
// shared memory (`Plant::External`, serve_plant.hpp).

#include <optional>
#include <stdexcept>

#include "leggo/control/controller.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/experiment/scenario.hpp"

namespace leggo::app {

class LiveRobot {
 public:
  enum class Plant { Simulated, External };

  /// Throws config::ConfigError for a scenario that does not load.
  explicit LiveRobot(const experiment::Scenario& scenario, Plant plant = Plant::Simulated)
      : setup_(experiment::loadScenarioSetup(scenario)),
        controller_(setup_.robot, setup_.params, setup_.gaits, scenario.gait),
        machine_(controller_, setup_.robot, setup_.runtime.machine) {
    if (plant == Plant::Simulated) {
      sim_.emplace(setup_.robot, scenario.terrain, setup_.sim);
      sim_->reset(machine_.sittingPosture());
      sim_->setFaults(scenario.faults);  // at the scenario's times: simulated time from the start, standing up included
    }
    machine_.requestStand();
  }
  LiveRobot(const LiveRobot&) = delete;
  LiveRobot& operator=(const LiveRobot&) = delete;

  /// One control tick on what the sensors read, with this twist: the command for the plant.
  const plant::JointCommand& control(const plant::PlantState& sensed, const trajectory::Twist& twist) {
    const auto state = machine_.state();
    // Degraded walks on five legs: it takes the twists as Walking does.
    const bool ready = state == runtime::RobotState::Standing || state == runtime::RobotState::Walking ||
                       state == runtime::RobotState::Degraded;
    machine_.tick(sensed, ready ? twist : trajectory::Twist{}, command_);
    return command_;
  }

  /// The in-process simulator: sense, control, step. Returns what the sensors read.
  const plant::PlantState& tick(const trajectory::Twist& twist) {
    const plant::PlantState& sensed = sim_->sense();
    sim_->step(control(sensed, twist));
    return sensed;
  }

  /// The in-process simulator (Plant::Simulated; a logic error otherwise).
  sim::Simulator& simulated() {
    if (!sim_) throw std::logic_error("LiveRobot: no in-process simulator (external plant)");
    return *sim_;
  }
  const sim::Simulator& simulated() const {
    if (!sim_) throw std::logic_error("LiveRobot: no in-process simulator (external plant)");
    return *sim_;
  }
  /// nullptr for an external plant.
  const sim::Simulator* simulator() const { return sim_ ? &*sim_ : nullptr; }
  sim::Simulator* simulator() { return sim_ ? &*sim_ : nullptr; }  ///< the viewer renders from its (mutable) MuJoCo data
  const runtime::RobotStateMachine& machine() const { return machine_; }
  runtime::RobotStateMachine& machine() { return machine_; }  ///< serve stops it when its plant falls silent
  const control::BodyEstimate& estimate() const { return controller_.estimate(); }
  const control::Controller& controller() const { return controller_; }
  double period() const { return controller_.period(); }
  control::ControllerMode mode() const { return controller_.params().mode; }
  const config::RuntimeSettings& runtimeSettings() const { return setup_.runtime; }
  const model::RobotModel& robot() const { return setup_.robot; }

 private:
  experiment::ScenarioSetup setup_;  // before the members that refer to it
  control::Controller controller_;
  runtime::RobotStateMachine machine_;
  std::optional<sim::Simulator> sim_;
  plant::JointCommand command_;
};

}  // namespace leggo::app
