#pragma once
// One scan of the ground around the robot, as a body-mounted lidar's
// driver would deliver it: the points where its rays met the ground, in
// the body frame at the time they were taken. The simulator's height
// scanner (sim/height_scanner.hpp) makes them from MuJoCo's rays; a robot's
// lidar driver would make them from its point cloud. Fixed size, no
// allocation: a scan is copied into the controller each time one arrives.

#include <Eigen/Core>
#include <array>

namespace leggo::plant {

struct HeightScan {
  static constexpr int kMaxPoints = 640;
  double stamp = -1.0;  ///< s, when it was taken (-1: none yet)
  int count = 0;        ///< points[0, count) are hits
  std::array<Eigen::Vector3f, kMaxPoints> points{};  ///< m, body frame at `stamp`
};

}  // namespace leggo::plant
