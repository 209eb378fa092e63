#include "leggo/control/map_localizer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "leggo/model/heading.hpp"
#include "leggo/model/math.hpp"

namespace leggo::control {
namespace {

using Sample = MapLocalizerData::Sample;

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

// An odometry position in the map, through T.
Eigen::Vector2d toMap(const MapLocalizerData& d, const Eigen::Vector2d& odom_xy) {
  return rotation(d.transform.z()) * odom_xy + d.transform.head<2>();
}

// The i-th kept sample, 0 the oldest.
const Sample& kept(const MapLocalizerData& d, std::size_t i) {
  const std::size_t n = MapLocalizerData::kHistory;
  return d.history[(d.newest + n - (d.count - 1 - i)) % n];
}

// The odometry pose at time s, interpolated between the kept samples around
// it (the newest for a stamp past it); false when s is older than the history.
bool odometryAt(const MapLocalizerData& d, double s, Sample& out) {
  if (d.count == 0 || s < kept(d, 0).t) return false;
  if (s >= kept(d, d.count - 1).t) {
    out = kept(d, d.count - 1);
    return true;
  }
  std::size_t lo = 0, hi = d.count - 1;  // t(lo) <= s < t(hi)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (kept(d, mid).t <= s ? lo : hi) = mid;
  }
  const Sample &a = kept(d, lo), &b = kept(d, hi);
  const double u = b.t > a.t ? (s - a.t) / (b.t - a.t) : 0.0;
  out = {s, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), model::wrapAngle(a.yaw + u * model::wrapAngle(b.yaw - a.yaw))};
  return true;
}

// T such that the odometry pose `odom` is `map` (x, y, yaw) in the map.
Eigen::Vector3d transformBetween(const Sample& odom, const Eigen::Vector3d& map) {
  const double theta = model::wrapAngle(map.z() - odom.yaw);
  const Eigen::Vector2d t = map.head<2>() - rotation(theta) * Eigen::Vector2d(odom.x, odom.y);
  return {t.x(), t.y(), theta};
}

bool symmetricPositiveDefinite(const Eigen::Matrix3d& m) {
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff())) return false;
  const Eigen::LLT<Eigen::Matrix3d> llt(m);
  return llt.info() == Eigen::Success && (m.diagonal().array() > 0.0).all();
}

CorrectionResult check(const MapLocalizerParams& p, const PoseCorrection& c, double now) {
  if (!p.enabled) return CorrectionResult::Disabled;
  if (!std::isfinite(c.stamp) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.yaw) ||
      !c.covariance.allFinite()) {
    return CorrectionResult::NotFinite;
  }
  if (!symmetricPositiveDefinite(c.covariance)) return CorrectionResult::NotPositiveDefinite;
  if (c.stamp > now + p.max_future) return CorrectionResult::FromTheFuture;
  if (c.stamp < now - p.max_latency) return CorrectionResult::TooOld;
  return CorrectionResult::Fused;
}

// The covariance of the transform z a correction gives: the correction's
// carried through J = ∂z/∂(x, y, ψ)_map.
Eigen::Matrix3d transformCovariance(const Sample& odom, const PoseCorrection& c, const Eigen::Vector3d& z) {
  const double s = std::sin(z.z()), co = std::cos(z.z());
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 2) = s * odom.x + co * odom.y;   // ∂t_x/∂ψ_map = −(R′ p_odom)_x
  J(1, 2) = -co * odom.x + s * odom.y;  // ∂t_y/∂ψ_map
  return J * c.covariance * J.transpose();
}

// P grown by the odometry's motion since it last grew, once that is a step
// walked or turned (a standing estimate's jitter never is).
void growByMotion(const MapLocalizerParams& p, MapLocalizerData& d, const Sample& now) {
  const double walked = std::hypot(now.x - d.counted_to.x, now.y - d.counted_to.y);
  const double turned = std::abs(model::wrapAngle(now.yaw - d.counted_to.yaw));
  if (walked < MapLocalizerData::kWalkStep && turned < MapLocalizerData::kTurnStep) return;
  const double position = p.position_drift * p.position_drift * walked;
  d.P(0, 0) += position;
  d.P(1, 1) += position;
  d.P(2, 2) += p.yaw_drift * p.yaw_drift * walked + p.turn_drift * p.turn_drift * turned;
  d.counted_to = now;
}

// The Kalman update of T with the transform z the correction gives.
void update(MapLocalizerData& d, const Sample& odom, const PoseCorrection& c, const Eigen::Vector3d& z) {
  const Eigen::Matrix3d R = transformCovariance(odom, c, z);
  Eigen::Vector3d innovation = z - d.transform;
  innovation.z() = model::wrapAngle(innovation.z());
  const Eigen::Matrix3d S = d.P + R;
  const Eigen::Matrix3d K = d.P * S.inverse();
  d.transform += K * innovation;
  d.transform.z() = model::wrapAngle(d.transform.z());
  const Eigen::Matrix3d P = (Eigen::Matrix3d::Identity() - K) * d.P;
  d.P = 0.5 * (P + P.transpose());
}

}  // namespace

std::string_view toString(CorrectionResult r) {
  switch (r) {
    case CorrectionResult::Fused: return "fused";
    case CorrectionResult::Disabled: return "disabled";
    case CorrectionResult::NotFinite: return "not_finite";
    case CorrectionResult::NotPositiveDefinite: return "not_positive_definite";
    case CorrectionResult::FromTheFuture: return "from_the_future";
    case CorrectionResult::TooOld: return "too_old";
    case CorrectionResult::Jump: return "jump";
  }
  return "";
}

void setMapTransform(MapLocalizerData& d, const BodyEstimate& e, const Eigen::Vector3d& map_pose,
                     const Eigen::Matrix3d& covariance) {
  const Sample odom{0.0, e.position.x(), e.position.y(), model::headingOf(e.orientation)};
  d.transform = transformBetween(odom, map_pose);
  d.P = covariance;
  d.counted_to = odom;
  d.localized = true;
}

void recordOdometry(const MapLocalizerParams& p, MapLocalizerData& d, double t, const BodyEstimate& e) {
  if (!e.valid) return;
  const Sample now{t, e.position.x(), e.position.y(), model::headingOf(e.orientation)};
  if (d.count > 0 && d.localized) {
    const double dt = std::max(0.0, t - kept(d, d.count - 1).t);
    d.P(2, 2) += p.gyro_drift * p.gyro_drift * dt;
    growByMotion(p, d, now);
  } else {
    d.counted_to = now;  // nothing to grow yet: motion counts from the first transform
  }
  d.newest = d.count == 0 ? 0 : (d.newest + 1) % MapLocalizerData::kHistory;
  d.count = std::min(d.count + 1, MapLocalizerData::kHistory);
  d.history[d.newest] = now;
}

CorrectionResult fuseCorrection(const MapLocalizerParams& p, MapLocalizerData& d, const PoseCorrection& c, double now) {
  CorrectionResult result = check(p, c, now);
  Sample odom;
  if (result == CorrectionResult::Fused && !odometryAt(d, c.stamp, odom)) result = CorrectionResult::TooOld;
  if (result == CorrectionResult::Fused && d.localized) {
    // Where the body was believed to be in the map when the pose was taken.
    const Eigen::Vector2d believed = toMap(d, {odom.x, odom.y});
    const double off = (believed - Eigen::Vector2d(c.x, c.y)).norm();
    if (off > p.max_jump) result = CorrectionResult::Jump;
    if (result == CorrectionResult::Fused) d.last_innovation = off;
  }
  d.counts[static_cast<std::size_t>(result)] += 1;
  if (result != CorrectionResult::Fused) return result;
  const Eigen::Vector3d z = transformBetween(odom, {c.x, c.y, c.yaw});
  if (!d.localized) {  // the first: T from it alone
    d.transform = z;
    d.P = transformCovariance(odom, c, z);
    d.localized = true;
    return result;
  }
  update(d, odom, c, z);
  return result;
}

BodyEstimate inMap(const MapLocalizerData& d, const BodyEstimate& e) {
  if (!d.localized) return e;
  BodyEstimate m = e;
  m.position.head<2>() = toMap(d, e.position.head<2>());
  m.velocity.head<2>() = rotation(d.transform.z()) * e.velocity.head<2>();
  m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(d.transform.z(), Eigen::Vector3d::UnitZ())) * e.orientation;
  return m;
}

}  // namespace leggo::control
