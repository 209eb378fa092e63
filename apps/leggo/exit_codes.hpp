#pragma once
// Exit status, a contract with scripts (DESIGN.md, "The command line").

namespace leggo::app {
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitFell = 3;
inline constexpr int kExitNoRobot = 4;  ///< no peer answered: teleop heard no robot; serve --plant shm or sim-driver found no RouDi or no driver
}  // namespace leggo::app
