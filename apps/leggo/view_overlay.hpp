#pragma once
// What `leggo view` draws over MuJoCo's scene: each foot's recent path (the
// simulator's tip sites), the support polygon of the feet the contact
// detector has on the ground with the centre of mass over it, the legs'
// workspaces (model/capability.hpp, on the ground under the body) and the
// push the mouse gives the body. Geoms are appended to the scene after
// mjv_updateScene, as far as its capacity allows.

#include <mujoco/mujoco.h>

#include <array>

#include <Eigen/Core>

#include "simulated_robot.hpp"
#include "view_controls.hpp"

namespace leggo::app {

class ViewOverlay {
 public:
  explicit ViewOverlay(const SimulatedRobot& live);
  /// Samples the feet (call once per control tick; keeps every 8th: 3 s of path at 800 Hz).
  void record(const sim::Simulator& sim);
  void draw(const SimulatedRobot& live, const ViewControls& controls, const Eigen::Vector3d& push, mjvScene& scene) const;

 private:
  static constexpr int kPathLength = 300;
  std::array<int, model::kNumLegs> tip_site_{};
  std::array<std::array<Eigen::Vector3d, kPathLength>, model::kNumLegs> path_{};
  int head_ = 0, count_ = 0, tick_ = 0;
};

}  // namespace leggo::app
