#pragma once
// A function of direction on the unit sphere, tabulated once and looked up
// in constant time, conservatively: on a longitude–latitude grid the value is
// interpolated bilinearly from the cell's corners and multiplied by the
// cell's correction — the smallest ratio of sampled to interpolated value at
// the cell's edge midpoints and centre (at most 1) — so the lookup never
// exceeds any sampled value, and between samples errs by second-order terms
// only. The Locomotion Model keeps one per gait for the workspace limit on
// the command's speed in each direction of (vx, vy, ωz·R), so the control
// tick looks up what would otherwise be a bisection over six legs' IK.
// Construction allocates; lookup() does not.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace leggo::locomotion {

class DirectionTable {
 public:
  DirectionTable() = default;
  /// `cells_around` cells in longitude (around the z axis), half as many in
  /// latitude. `sample(u)` is called on (2·cells_around) × (cells_around + 1)
  /// grid points, in order of latitude then longitude, with the previous
  /// sample's value as a hint (negative for the first).
  DirectionTable(int cells_around, const std::function<double(const Eigen::Vector3d& u, double hint)>& sample);

  /// The conservative value for direction u (any non-zero length).
  double lookup(const Eigen::Vector3d& u) const;


 private:
  int around_ = 0, up_ = 0;
  std::vector<double> corners_;  // (up_ + 1) rows × around_ columns (longitude wraps)
  std::vector<double> factor_;   // up_ rows × around_ columns
};

}  // namespace leggo::locomotion
