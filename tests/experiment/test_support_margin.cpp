// The support margin against distances worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "leggo/experiment/support_margin.hpp"

namespace leggo::experiment {
namespace {

using Feet = std::array<Eigen::Vector2d, model::kNumLegs>;
using Down = std::array<bool, model::kNumLegs>;

// Four feet on the corners of a 2 m square, the middle pair lifted; the
// middle pair sits on the square's left and right edges when down.
const Feet kFeet = {Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 1),
                    Eigen::Vector2d(1, -1), Eigen::Vector2d(0, -1), Eigen::Vector2d(-1, -1)};

TEST(SupportMargin, InsideASquareItIsTheDistanceToTheNearestEdge) {
  const Down corners = {true, false, true, true, false, true};
  EXPECT_NEAR(supportMargin(kFeet, corners, {0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(supportMargin(kFeet, corners, {0.5, 0}), 0.5, 1e-12);
  EXPECT_NEAR(supportMargin(kFeet, corners, {0.2, -0.9}), 0.1, 1e-12);
  // Feet on an edge change nothing.
  const Down all = {true, true, true, true, true, true};
  EXPECT_NEAR(supportMargin(kFeet, all, {0.5, 0}), 0.5, 1e-12);
}

TEST(SupportMargin, OutsideItIsMinusTheDistanceToTheHull) {
  const Down corners = {true, false, true, true, false, true};
  EXPECT_NEAR(supportMargin(kFeet, corners, {2, 0}), -1.0, 1e-12);
  EXPECT_NEAR(supportMargin(kFeet, corners, {2, 2}), -std::sqrt(2.0), 1e-12);
}

TEST(SupportMargin, ATriangleOnFiveLegsEdge) {
  // Three feet: (1, 1), (-1, 1), (1, -1); the centre lies on the hypotenuse.
  const Down three = {true, false, true, true, false, false};
  EXPECT_NEAR(supportMargin(kFeet, three, {0, 0}), 0.0, 1e-12);
  // Moved towards the right-angle corner (1, 1) by 0.1 along the diagonal's normal.
  const double d = 0.1 / std::sqrt(2.0);
  EXPECT_NEAR(supportMargin(kFeet, three, {d, d}), 0.1, 1e-12);
  EXPECT_NEAR(supportMargin(kFeet, three, {-d, -d}), -0.1, 1e-12);
}

TEST(SupportMargin, TwoFeetAreASegmentOneAPointNoneNothing) {
  const Down two = {true, false, false, true, false, false};  // (1, 1) and (1, -1)
  EXPECT_NEAR(supportMargin(kFeet, two, {0, 0}), -1.0, 1e-12);
  EXPECT_NEAR(supportMargin(kFeet, two, {0, 3}), -std::sqrt(1.0 + 4.0), 1e-12);
  const Down one = {false, false, false, false, false, true};  // (-1, -1)
  EXPECT_NEAR(supportMargin(kFeet, one, {2, 3}), -5.0, 1e-12);
  EXPECT_TRUE(std::isnan(supportMargin(kFeet, Down{}, {0, 0})));
}

}  // namespace
}  // namespace leggo::experiment
