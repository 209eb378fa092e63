#pragma once
// What `leggo serve` says on rt/diagnostics: a diagnostic_msgs/DiagnosticArray
// with one status per leg (OK, or ERROR with the detector, joint and time of
// its failure and whether it was parked), one for the IMU (ERROR while its
// samples have stopped) and one for the robot (its state machine's state:
// WARN when degraded, ERROR in e-stop with the reason). While the plant
// sends no state (a driver died), every status that reads its sensors —
// the IMU and the legs — is STALE and says for how long, instead of
// repeating the last judgement as if it were current. The names follow the
// "component: part" style a diagnostic_aggregator groups by.
// Builds strings: for the publishing loop, not the control tick.

#include <string>

#include "leggo/control/leg_health.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/ros/ros_messages.hpp"

namespace leggo::runtime {

struct HealthSnapshot {
  const control::LegHealthData* health = nullptr;  ///< required
  int parked_leg = -1;                             ///< −1: none
  RobotState state = RobotState::Idle;
  const char* stop_reason = "";                    ///< when in EStop
  double time = 0.0;                               ///< s, the stamp (simulated or robot time)
  std::string robot = "robot";                     ///< the robot's name, the robot status's hardware_id
  double plant_silent_for = -1.0;                  ///< s since the plant's last state while it sends none; < 0: it does
};

ros::DiagnosticArray healthDiagnostics(const HealthSnapshot& s);

/// Changes whenever any status's level or reason would: publish again on a change.
std::string healthSignature(const HealthSnapshot& s);

/// When to publish rt/diagnostics: at once on a change of signature, and
/// every `interval` seconds of the caller's clock regardless — so that an
/// ERROR is repeated while it holds (ROS tools call a silent source stale).
/// The clock must advance while the plant is silent: serve gives its
/// monotonic clock, not the plant's (frozen) time.
class DiagnosticsSchedule {
 public:
  explicit DiagnosticsSchedule(double interval = 1.0) : interval_(interval) {}
  /// Whether to publish now; if so, remembers `signature` and `now`.
  bool due(double now, const std::string& signature);

 private:
  double interval_;
  double next_ = -1e300;
  std::string last_;
};

}  // namespace leggo::runtime
