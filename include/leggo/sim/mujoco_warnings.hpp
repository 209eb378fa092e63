#pragma once
// MuJoCo's warnings (a full contact buffer, a bad inertia, an unstable
// simulation), captured instead of MuJoCo's default of appending them to
// MUJOCO_LOG.TXT in the working directory: each is counted, the first kept,
// and the first few are printed to leggo's own output (stderr). A run puts
// the count and the first message into metrics.json.

#include <string>

namespace leggo::sim {

struct MujocoWarnings {
  long count = 0;
  std::string first;  ///< empty when none
};

/// Route MuJoCo's warnings here (idempotent; the simulator calls it).
void captureMujocoWarnings();

/// The warnings since the last reset (a run resets at its start).
MujocoWarnings mujocoWarnings();
void resetMujocoWarnings();

}  // namespace leggo::sim
