#pragma once
// What `leggo serve` says on rt/diagnostics: a diagnostic_msgs/DiagnosticArray
// with one status per leg (OK, or ERROR with the detector, joint and time of
// its failure and whether it was parked), one for the IMU (ERROR while its
// samples have stopped) and one for the robot (its state machine's state:
// WARN when degraded, ERROR in e-stop with the reason). The names follow
// the "component: part" style a diagnostic_aggregator groups by.
// Builds strings: for the publishing loop, not the control tick.

#include <string>

#include "leggo/control/leg_health.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/runtime/ros_messages.hpp"

namespace leggo::runtime {

struct HealthSnapshot {
  const control::LegHealthData* health = nullptr;  ///< required
  int parked_leg = -1;                             ///< −1: none
  RobotState state = RobotState::Idle;
  const char* stop_reason = "";                    ///< when in EStop
  double time = 0.0;                               ///< s, the stamp (simulated or robot time)
  std::string robot = "robot";                     ///< the robot's name, the robot status's hardware_id
};

ros::DiagnosticArray healthDiagnostics(const HealthSnapshot& s);

/// Changes whenever any status's level or reason would: publish again on a change.
std::string healthSignature(const HealthSnapshot& s);

}  // namespace leggo::runtime
