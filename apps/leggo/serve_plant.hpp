#pragma once
// What `leggo serve` runs its controller against — one serve loop, two plants:
//   SimulatedPlant  the scenario's simulator in this process, paced by the
//                   loop's own 800 Hz deadlines
//   ShmPlant        a driver process over iceoryx shared memory (shm_plant.hpp),
//                   paced by the driver's states
// Each tick: next() waits for the tick and gives what the sensors read (or
// nullptr: the plant fell silent, and silence() says how), the controller
// computes, apply() sends the command.

#include <cstdio>

#include "live_robot.hpp"
#include "leggo/plant/plant_state.hpp"
#include "leggo/runtime/periodic_loop.hpp"

namespace leggo::app {

class ServePlant {
 public:
  virtual ~ServePlant() = default;
  /// Blocks until the next tick; the sensors' state, or nullptr when the plant has gone silent.
  virtual const plant::PlantState* next() = 0;
  virtual void apply(const plant::JointCommand& command) = 0;
  /// Why next() gave nullptr (a stable string: the state machine keeps the pointer as its stop reason).
  virtual const char* silence() const = 0;
  /// The plant's part of serve's summary: its timing and counts.
  virtual void printSummary() const = 0;
  /// Lets go of the plant as serve ends with `exit_code` (a link that cannot
  /// be closed ends the process with that code: hardware::closeLinkWithin).
  virtual void release(int /*exit_code*/) {}
};

class SimulatedPlant final : public ServePlant {
 public:
  SimulatedPlant(sim::Simulator& sim, double period, std::size_t expected_ticks)
      : sim_(sim), loop_(period, expected_ticks) {}

  const plant::PlantState* next() override {
    if (started_) loop_.wait();  // the first tick runs at once, as the loop's clock starts
    started_ = true;
    return &sim_.sense();
  }
  void apply(const plant::JointCommand& command) override { sim_.step(command); }
  const char* silence() const override { return ""; }  // it never is
  void printSummary() const override {
    const runtime::LoopStatistics s = loop_.statistics();
    const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    std::printf("  loop: %llu periods of %.0f us, jitter p50 %.1f us, p99 %.1f us, max %.1f us, "
                "%llu overruns skipping %llu periods\n",
                u(s.periods), 1e6 * loop_.period(), s.jitter_p50_us, s.jitter_p99_us, s.jitter_max_us, u(s.overruns),
                u(s.skipped_periods));
  }

 private:
  sim::Simulator& sim_;
  runtime::PeriodicLoop loop_;
  bool started_ = false;
};

}  // namespace leggo::app
