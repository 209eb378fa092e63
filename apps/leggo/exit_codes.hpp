#pragma once
// Exit status, a contract with scripts (the README says it per command).

namespace leggo::app {
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitFell = 3;
inline constexpr int kExitNoRobot = 4;  ///< no peer answered: teleop heard no robot; serve --plant shm or sim-driver found no RouDi or no driver
inline constexpr int kExitIncomplete = 5;  ///< a campaign with planned runs that did not finish (not run, interrupted, no result)
inline constexpr int kExitStalled = 6;  ///< a run that made no progress along its commanded path for the scenario's stall_after
inline constexpr int kExitShortOfGoal = 7;  ///< a run on a path that ended farther than its goal_tolerance from the goal
/// A run that ran to its end, whatever the robot did: complete, fallen or stalled (a result, not a failure to run).
inline constexpr bool ranToItsEnd(int status) {
  return status == kExitOk || status == kExitFell || status == kExitStalled || status == kExitShortOfGoal;
}
/// Ended by signal `signo` (a run stopped and kept its folder; a batch passed it on and waited): 128 + signo.
inline constexpr int exitForSignal(int signo) { return 128 + signo; }
}  // namespace leggo::app
