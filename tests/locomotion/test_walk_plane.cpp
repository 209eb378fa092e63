// The walk plane's fit and frames, against independent computations: the
// least-squares plane against Eigen's column-pivoting QR on the full design
// matrix (not the centred normal equations the fit solves), planes and
// rotations against hand-derived cases.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <numbers>

#include "leggo/locomotion/walk_plane.hpp"

namespace leggo::locomotion {
namespace {

using Points = std::array<Eigen::Vector3d, model::kNumLegs>;

// Bruce-like footholds: three a side, a metre fore-aft, 0.9 m across.
Points footholds(double (*height)(double, double)) {
  const double xs[3] = {0.5, 0.0, -0.5};
  Points p;
  for (int i = 0; i < 6; ++i) {
    const double x = xs[i % 3], y = i < 3 ? 0.45 : -0.45;
    p[static_cast<std::size_t>(i)] = Eigen::Vector3d(x, y, height(x, y));
  }
  return p;
}

TEST(WalkPlane, PointsOnAPlaneGiveItExactly) {
  const Points p = footholds([](double x, double y) { return -0.39 + 0.2 * x - 0.1 * y; });
  WalkPlane w;
  ASSERT_TRUE(fitWalkPlane(p, w));
  EXPECT_NEAR(w.gradient.x(), 0.2, 1e-12);
  EXPECT_NEAR(w.gradient.y(), -0.1, 1e-12);
  EXPECT_NEAR(w.offset, -0.39, 1e-12);
}

TEST(WalkPlane, RocksGiveTheLeastSquaresPlane) {
  // A 10° ramp with rocks under some feet: the fit must be the least-squares
  // solution, here computed by QR on [1 x y] z.
  Points p = footholds([](double x, double) { return std::tan(0.1745) * x; });
  const double rocks[6] = {0.05, -0.03, 0.0, 0.08, 0.01, -0.06};
  Eigen::Matrix<double, 6, 3> a;
  Eigen::Matrix<double, 6, 1> b;
  for (int i = 0; i < 6; ++i) {
    p[static_cast<std::size_t>(i)].z() += rocks[i];
    const Eigen::Vector3d& q = p[static_cast<std::size_t>(i)];
    a.row(i) << 1.0, q.x(), q.y();
    b(i) = q.z();
  }
  const Eigen::Vector3d lsq = a.colPivHouseholderQr().solve(b);
  WalkPlane w;
  ASSERT_TRUE(fitWalkPlane(p, w));
  EXPECT_NEAR(w.offset, lsq(0), 1e-12);
  EXPECT_NEAR(w.gradient.x(), lsq(1), 1e-12);
  EXPECT_NEAR(w.gradient.y(), lsq(2), 1e-12);
}

TEST(WalkPlane, PointsOnALineAreNoPlane) {
  Points p;
  for (int i = 0; i < 6; ++i) p[static_cast<std::size_t>(i)] = Eigen::Vector3d(0.1 * i, 0.2 * i, 0.05 * i);
  WalkPlane w;
  w.gradient = Eigen::Vector2d(7.0, 7.0);
  EXPECT_FALSE(fitWalkPlane(p, w));
  EXPECT_EQ(w.gradient, Eigen::Vector2d(7.0, 7.0)) << "unchanged";
}

TEST(WalkPlane, TheLevelFrameUndoesTiltButNotHeading) {
  // A body pitched nose up by 10°: body-to-world is a rotation about y, and
  // the vertical in the body frame is its transpose's z. The level frame
  // is then the world frame (no heading to undo).
  const double pitch = -10.0 * std::numbers::pi / 180.0;  // about +y: negative is nose up
  const Eigen::Matrix3d body_to_world = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d up = body_to_world.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d level = levelFromBody(up);
  EXPECT_LT((level - body_to_world).norm(), 1e-12);
  EXPECT_LT((level.row(2).transpose() - up).norm(), 1e-12);
  // Rolled and pitched and turned: the body's x stays in the vertical plane it heads along.
  const Eigen::Matrix3d turned = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d l2 = levelFromBody(turned.transpose() * Eigen::Vector3d::UnitZ());
  EXPECT_LT((l2 * turned.transpose() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT(std::abs(std::atan2((l2 * Eigen::Vector3d::UnitX()).y(), (l2 * Eigen::Vector3d::UnitX()).x())), 0.01)
      << "no turn about the vertical beyond the tilt's own coupling";
}

TEST(WalkPlane, NormalAndPosedPart) {
  const double slope = 0.2;
  const Eigen::Vector3d n = planeNormal(Eigen::Vector2d(std::tan(slope), 0.0));
  EXPECT_NEAR(n.x(), -std::sin(slope), 1e-12);
  EXPECT_NEAR(n.z(), std::cos(slope), 1e-12);
  // Half of a 0.3 gradient; then a 0.4 gradient cut to 10°, direction kept.
  EXPECT_LT((posedGradient(Eigen::Vector2d(0.3, 0.0), 0.5, 0.35) - Eigen::Vector2d(0.15, 0.0)).norm(), 1e-12);
  const Eigen::Vector2d cut = posedGradient(Eigen::Vector2d(0.3, 0.4), 1.0, 10.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(cut.norm(), std::tan(10.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_NEAR(cut.y() / cut.x(), 0.4 / 0.3, 1e-12);
}

}  // namespace
}  // namespace leggo::locomotion
