#pragma once
// A point's nearest point on a segment of a polyline (a path), in the
// plane: what the path follower, the path score and the progress along a
// path all measure against.

#include <Eigen/Core>
#include <algorithm>

namespace leggo::model {

struct SegmentProjection {
  double share = 0.0;                                ///< along a → b, in [0, 1] (0 for a segment of no length)
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< the point less its nearest point on the segment
};

inline SegmentProjection projectOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  SegmentProjection s;
  s.share = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  s.offset = p - (a + s.share * ab);
  return s;
}

}  // namespace leggo::model
