#pragma once
// `leggo serve --plant shm`: the plant is a driver process on the other side
// of iceoryx shared memory (hardware/shm_link.hpp) — `leggo sim-driver` or a
// robot's own. The driver's states pace the loop: each tick waits for the
// next one, the controller answers it with a command carrying its sequence
// number. A driver whose newest state is older than `timeout_periods`
// control periods is silent: next() gives nullptr and serve e-stops; the
// commands then ask the drives to damp. States from two senders at once (a
// second driver that did not go through DriverLink's lock: their sequence
// numbers interleave, read as restarts several times a second) stop the
// robot the same way, for good, saying so. Nothing in next() or apply()
// allocates.

#include <memory>
#include <string>
#include <vector>

#include "leggo/runtime/serve_plant.hpp"
#include "leggo/hardware/sender_watch.hpp"
#include "leggo/hardware/shm_link.hpp"

namespace leggo::runtime {

class ShmPlant final : public ServePlant {
 public:
  /// Joins iceoryx and waits up to `first_state_wait_s` for the driver's
  /// first state. Throws hardware::LinkError (no RouDi; no driver in time).
  ShmPlant(const std::string& link_name, double period, int timeout_periods, double first_state_wait_s,
           std::size_t expected_ticks);

  const plant::PlantState* next() override;
  void apply(const plant::JointCommand& command) override;
  const char* silence() const override { return reason_; }
  void printSummary() const override;
  void release(int exit_code) override;

 private:
  /// Whether the link's restarts, `now`, say that two drivers send states (sets reason_).
  bool twoSenders(std::int64_t now);
  /// Sends a Damp command; returns nullptr (no state) for next().
  const plant::PlantState* damp();

  std::unique_ptr<hardware::ControllerLink> link_;
  std::string link_name_;
  double period_;
  std::int64_t timeout_ns_;
  plant::PlantState state_;
  std::uint64_t answers_ = 0;         // the sequence number of the state in hand
  std::int64_t last_arrival_ns_ = 0;  // when it arrived
  bool started_ = false;
  hardware::LinkCounters at_start_;
  bool silent_ = false;
  std::uint64_t silences_ = 0, resumptions_ = 0;
  double first_silence_after_ = 0.0;  // s from the last state to the decision, the first time
  double last_silence_after_ = 0.0;   // … the latest time
  double timeout_periods_;
  hardware::SenderWatch senders_;  // two drivers on the link: e-stop for good
  char reason_[160] = "";
  std::vector<double> state_age_us_;  // driver's stamp → this tick took it
  std::vector<double> compute_us_;    // state taken → its command sent
};

}  // namespace leggo::runtime
