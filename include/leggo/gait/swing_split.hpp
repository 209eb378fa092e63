#pragma once

namespace leggo::gait {

/// Swing split into its three sub-signals, as shares of the swing duration.
struct SwingSplit {
  double liftoff = 0.25;
  double midswing = 0.5;
  double touchdown = 0.25;
};

}  // namespace leggo::gait
