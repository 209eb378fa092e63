#include "leggo/locomotion/direction_table.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leggo::locomotion {
namespace {

using model::kPi;

Eigen::Vector3d fromAngles(double lon, double lat) {
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

double bilinear(double v00, double v10, double v01, double v11, double a, double b) {
  return (1.0 - a) * (1.0 - b) * v00 + a * (1.0 - b) * v10 + (1.0 - a) * b * v01 + a * b * v11;
}

}  // namespace

DirectionTable::DirectionTable(int cells_around,
                               const std::function<double(const Eigen::Vector3d&, double)>& sample)
    : around_(cells_around), up_(cells_around / 2) {
  // Samples at half the cell spacing: a cell's 3 × 3 points are its corners,
  // edge midpoints and centre.
  const int nlon = 2 * around_;  // longitude wraps: column nlon is column 0
  const int nlat = 2 * up_ + 1;
  std::vector<double> grid(static_cast<std::size_t>(nlon * nlat));
  auto at = [&](int j, int i) -> double& { return grid[static_cast<std::size_t>(j * nlon + i % nlon)]; };
  double hint = -1.0;
  for (int j = 0; j < nlat; ++j) {
    const double lat = -0.5 * kPi + kPi * j / (nlat - 1);
    for (int i = 0; i < nlon; ++i) {
      // At the poles every longitude is the same direction.
      const bool pole = j == 0 || j == nlat - 1;
      at(j, i) = pole && i > 0 ? at(j, 0) : sample(fromAngles(-kPi + 2.0 * kPi * i / nlon, lat), hint);
      hint = at(j, i);
    }
  }
  corners_.resize(static_cast<std::size_t>((up_ + 1) * around_));
  for (int cj = 0; cj <= up_; ++cj)
    for (int ci = 0; ci < around_; ++ci) corners_[static_cast<std::size_t>(cj * around_ + ci)] = at(2 * cj, 2 * ci);
  factor_.resize(static_cast<std::size_t>(up_ * around_));
  for (int cj = 0; cj < up_; ++cj) {
    for (int ci = 0; ci < around_; ++ci) {
      const int j = 2 * cj, i = 2 * ci;
      double f = 1.0;
      for (int dj = 0; dj <= 2; ++dj) {
        for (int di = 0; di <= 2; ++di) {
          const double interpolated =
              bilinear(at(j, i), at(j, i + 2), at(j + 2, i), at(j + 2, i + 2), 0.5 * di, 0.5 * dj);
          if (interpolated > 0.0) f = std::min(f, at(j + dj, i + di) / interpolated);
        }
      }
      factor_[static_cast<std::size_t>(cj * around_ + ci)] = f;
    }
  }
}

double DirectionTable::lookup(const Eigen::Vector3d& u) const {
  const double n = u.norm();
  const double lon = std::atan2(u.y(), u.x());                     // [−π, π]
  const double lat = std::asin(std::clamp(u.z() / n, -1.0, 1.0));  // [−π/2, π/2]
  const double x = std::clamp((lon + kPi) / (2.0 * kPi) * around_, 0.0, static_cast<double>(around_));
  const double y = std::clamp((lat + 0.5 * kPi) / kPi * up_, 0.0, static_cast<double>(up_));
  const int ci = std::min(static_cast<int>(x), around_ - 1);
  const int cj = std::min(static_cast<int>(y), up_ - 1);
  const int ci1 = (ci + 1) % around_;
  auto corner = [&](int j, int i) { return corners_[static_cast<std::size_t>(j * around_ + i)]; };
  const double v = bilinear(corner(cj, ci), corner(cj, ci1), corner(cj + 1, ci), corner(cj + 1, ci1), x - ci, y - cj);
  return factor_[static_cast<std::size_t>(cj * around_ + ci)] * v;
}

}  // namespace leggo::locomotion
