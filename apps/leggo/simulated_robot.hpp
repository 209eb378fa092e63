#pragma once
// A scenario's simulator as the subcommands that run it in real time use it
// (view, serve --plant sim, sim-driver): seated where the state machine
// starts, the scenario's faults at their times. SimulatedRobot is the
// viewer's LiveRobot on it; SimulatedPlant is the serve loop's plant on it,
// paced by the loop's own 800 Hz deadlines.

#include <cstdio>
#include <memory>

#include "leggo/experiment/scenario.hpp"
#include "leggo/runtime/live_robot.hpp"
#include "leggo/runtime/periodic_loop.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/runtime/serve_plant.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::app {

/// The simulator of a scenario, seated where the state machine starts (it
/// stands the robot up), the scenario's faults armed.
inline std::unique_ptr<sim::Simulator> seatedSimulator(const experiment::Scenario& scenario,
                                                       const experiment::ScenarioSetup& setup) {
  auto s = std::make_unique<sim::Simulator>(setup.robot, scenario.terrain, setup.sim);
  s->reset(runtime::sittingPosture(setup.robot, setup.runtime.machine.sit_height));
  s->setFaults(scenario.faults);  // at the scenario's times: simulated time from the start, standing up included
  return s;
}

/// The viewer's robot: a LiveRobot (its HUD and overlay read the controller
/// and the state machine) with the scenario's simulator as its plant.
class SimulatedRobot : public runtime::LiveRobot {
 public:
  /// Throws config::ConfigError for a scenario that does not load.
  explicit SimulatedRobot(const experiment::Scenario& scenario)
      : SimulatedRobot(scenario, experiment::loadScenarioSetup(scenario)) {}

  /// Sense, control, step. Returns what the sensors read.
  const plant::PlantState& tick(const trajectory::Twist& twist) {
    const plant::PlantState& sensed = sim_->sense();
    sim_->step(control(sensed, twist));
    return sensed;
  }
  sim::Simulator& simulated() { return *sim_; }  ///< the viewer renders from its (mutable) MuJoCo data
  const sim::Simulator& simulated() const { return *sim_; }

 private:
  SimulatedRobot(const experiment::Scenario& scenario, const experiment::ScenarioSetup& setup)
      : LiveRobot(setup), sim_(seatedSimulator(scenario, setup)) {}

  std::unique_ptr<sim::Simulator> sim_;
};

class SimulatedPlant final : public runtime::ServePlant {
 public:
  SimulatedPlant(std::unique_ptr<sim::Simulator> sim, double period, std::size_t expected_ticks)
      : sim_(std::move(sim)), loop_(period, expected_ticks) {}

  const plant::PlantState* next() override {
    if (started_) loop_.wait();  // the first tick runs at once, as the loop's clock starts
    started_ = true;
    return &sim_->sense();
  }
  void apply(const plant::JointCommand& command) override { sim_->step(command); }
  const char* silence() const override { return ""; }  // it never is
  void printSummary() const override {
    const runtime::LoopStatistics s = loop_.statistics();
    const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    std::printf("  loop: %llu periods of %.0f us, jitter p50 %.1f us, p99 %.1f us, max %.1f us, "
                "%llu overruns skipping %llu periods\n",
                u(s.periods), 1e6 * loop_.period(), s.jitter_p50_us, s.jitter_p99_us, s.jitter_max_us, u(s.overruns),
                u(s.skipped_periods));
  }
  bool truth(runtime::PlantTruth& out) const override {
    const sim::GroundTruth g = sim_->truth();
    out = {g.position, g.orientation, g.linear_velocity, g.angular_velocity};
    return true;
  }

 private:
  std::unique_ptr<sim::Simulator> sim_;
  runtime::PeriodicLoop loop_;
  bool started_ = false;
};

}  // namespace leggo::app
