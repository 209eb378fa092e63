#pragma once
// What a run keeps of each control tick: the log row (controller outputs,
// ground truth, sensors), the metrics it feeds, and the actuator states the
// metrics need beside it. One call per tick; the caller owns the files.

#include <array>
#include <string>

#include "leggo/control/controller.hpp"
#include "leggo/experiment/metrics.hpp"
#include "leggo/experiment/run_log.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::experiment {

class RunRecorder {
 public:
  /// `stall_after`: the scenario's, s (path_progress.hpp); the joints' speeds
  /// are scored against `envelope`.
  RunRecorder(double step_frequency, double mass, double stall_after, const model::JointSpeedEnvelope& envelope)
      : metrics_(step_frequency, mass, stall_after) {
    metrics_.setJointSpeedEnvelope(envelope);
  }

  /// Fill the row for the tick just simulated and add it to the metrics.
  const RunRow& record(const trajectory::Twist& command, const plant::PlantState& sensed,
                       const plant::JointCommand& joint_command, const control::Controller& controller,
                       const sim::Simulator& sim, const sim::GroundTruth& truth);

  /// Score the run against the scenario's path (metrics path_following).
  void setPath(const ScenarioPath& path) { metrics_.setPath(path); }
  Metrics finish() const { return metrics_.finish(); }
  /// Progress along the commanded path, up to the row recorded last.
  const PathProgress& progress() const { return metrics_.progress(); }

 private:
  RunRow row_;
  MetricsAccumulator metrics_;
  std::array<double, plant::kNumJoints> thermal_{}, sea_force_{}, sea_deflection_{};
};

/// "t = 1.002 s: command (vx 1.000 m/s, …) limited by workspace to (vx 0.597, …), scale 0.597 at 1.000 Hz"
std::string limitNotice(const locomotion::CommandLimit& limit, double t);
/// "t = 1.002 s: step frequency raised from 1.000 Hz to 1.675 Hz for the command" (or "back to").
std::string frequencyNotice(double asked, double target, double t);
/// "tripod walks at most 1.071 m/s straight ahead at 1.832 Hz within the
/// joints' speed envelope and the workspace": what a gait can walk, as the
/// load-time notice and `leggo serve` say it.
std::string walkableText(const std::string& gait, const locomotion::LocomotionModel::TopSpeed& top);
/// Said once when the run loads: the scenario's fastest command against the
/// fastest the limits let its gait walk straight ahead (at the scenario's
/// step frequency, or at the best one where the controller adapts it); ""
/// when every command is within it.
std::string commandBeyondLimitsNotice(const Scenario& scenario, const locomotion::LocomotionModel& model);
/// Throws config::ConfigError (at the scenario's step_frequency) when the
/// scenario asks to move in a gait that cannot walk at all at the frequency
/// its controller keeps (the swing's lift alone past the joints' speed
/// envelope: the limiter would cut every command to zero), saying up to
/// which frequency the gait walks.
void checkCommandWalkable(const Scenario& scenario, const locomotion::LocomotionModel& model);

}  // namespace leggo::experiment
