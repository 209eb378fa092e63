#pragma once
// What became of each injected fault, measured against the simulator's
// ground truth for metrics.json: when the controller's leg-health monitor
// declared it (detection delay), what it declared that nothing caused
// (false alarms), and how the robot walked on after it: distance, speed as
// a share of its speed before the fault, and heading deviation (how far it
// strayed sideways from the line it was on, per metre walked), and the
// static support margin (support_margin.hpp) before it and once the robot
// has had kSettle seconds to react.
// The speed before is the last FaultReport::kBefore seconds' before it.

#include <nlohmann/json.hpp>

#include <vector>

#include "leggo/control/leg_health.hpp"
#include "leggo/sim/fault.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::experiment {

class FaultReport {
 public:
  /// s: the speed before a fault is measured over this long before it (from
  /// the start, when the fault comes sooner), not from the standing start.
  static constexpr double kBefore = 3.0;
  /// s after a fault before its support margin counts: detection (≤ 0.5 s) and parking (0.5 s).
  static constexpr double kSettle = 1.0;
  explicit FaultReport(const sim::Faults& faults);
  /// Every tick, after the step: plant time and ground truth.
  void observe(double t, const sim::GroundTruth& truth);
  /// At the end of the run: the monitor's final state, whether it fell.
  nlohmann::json finish(const control::LegHealthData& health, bool fell) const;

 private:
  struct Watch {
    sim::Fault fault;
    bool started = false;
    bool before_set = false;
    Eigen::Vector2d before = Eigen::Vector2d::Zero();  ///< m, where the body was kBefore seconds earlier
    double before_t = 0.0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();  ///< m, where the body was when it struck
    double heading = 0.0;                          ///< rad, the body's heading then
    std::vector<double> margin_before, margin_after;  ///< m, sampled every kMarginEvery ticks
  };
  static constexpr int kMarginEvery = 8;
  long ticks_ = 0;
  std::vector<Watch> watches_;
  double last_t_ = 0.0;
  Eigen::Vector2d last_ = Eigen::Vector2d::Zero();
};

}  // namespace leggo::experiment
