#include "leggo/model/leg_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace leggo::model {

// Leg frame to body frame (mount yaw), and its inverse.
Eigen::Matrix3d legToBody(const LegModel& leg) {
  const double c = leg.mountCos(), s = leg.mountSin();
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}
Eigen::Matrix3d bodyToLeg(const LegModel& leg) { return legToBody(leg).transpose(); }

namespace {

Eigen::Matrix3d jacobianInLegFrame(const LegModel& leg, const LegTrig& t) {
  const auto& l = leg.links;
  const double r = l.coxa + l.femur * t.c2 + l.tibia * t.c23;
  const double dr_dq2 = -l.femur * t.s2 - l.tibia * t.s23;
  const double dz_dq2 = l.femur * t.c2 + l.tibia * t.c23;
  const double dr_dq3 = l.tibia * t.s23;
  const double dz_dq3 = -l.tibia * t.c23;
  Eigen::Matrix3d j;
  j << -r * t.s1, dr_dq2 * t.c1, dr_dq3 * t.c1,  //
      r * t.c1, dr_dq2 * t.s1, dr_dq3 * t.s1,    //
      0.0, dz_dq2, dz_dq3;
  return j;
}

Eigen::Matrix3d jacobianInLegFrame(const LegModel& leg, const JointVector& q) {
  return jacobianInLegFrame(leg, LegTrig(q));
}

bool allFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

struct PlanarSolution {
  double q2 = 0.0;
  double q3 = 0.0;
  bool reachable = false;
};

// Femur–tibia as a planar two-link chain from the femur pivot to a point at
// radial distance r (from the coxa axis) and height z, knee-up branch.
PlanarSolution solvePlanar(const LinkLengths& l, double r, double z) {
  const double rho = r - l.coxa;
  const double d2 = rho * rho + z * z;
  const double cos_knee = (d2 - l.femur * l.femur - l.tibia * l.tibia) / (2.0 * l.femur * l.tibia);
  PlanarSolution s;
  s.reachable = cos_knee >= -1.0 && cos_knee <= 1.0;
  // Knee-up: q3 = +acos(.) folds the tibia below the femur's line.
  const double c3 = std::clamp(cos_knee, -1.0, 1.0);
  const double s3 = std::sqrt(1.0 - c3 * c3);  // sin q3 ≥ 0 on this branch
  s.q3 = std::acos(c3);
  s.q2 = std::atan2(z, rho) + std::atan2(l.tibia * s3, l.femur + l.tibia * c3);
  return s;
}

// Projected damped Gauss–Newton on the box of joint limits: minimises the tip
// distance to the target when the exact solution is unreachable or outside the
// limits. A joint pinned at a bound by a step that pushes outwards is frozen for
// that step so the remaining joints still make progress. Fixed iteration budget:
// bounded time inside the tick.
JointVector refineWithinLimits(const LegModel& leg, const Eigen::Vector3d& target_leg,
                               JointVector q) {
  constexpr int kIterations = 40;
  constexpr double kDamping = 1e-4;  // m; keeps the step finite near singularities
  for (int it = 0; it < kIterations; ++it) {
    const Eigen::Vector3d e = target_leg - tipInLegFrame(leg, q);
    if (e.squaredNorm() < 1e-26) break;
    Eigen::Matrix3d j = jacobianInLegFrame(leg, q);
    const Eigen::Vector3d gradient = j.transpose() * e;  // descent direction in q
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const auto& lim = leg.joints[static_cast<std::size_t>(k)];
      const bool at_min = q[k] <= lim.min && gradient[k] < 0.0;
      const bool at_max = q[k] >= lim.max && gradient[k] > 0.0;
      if (at_min || at_max) j.col(k).setZero();
    }
    const Eigen::Matrix3d h = j.transpose() * j + kDamping * kDamping * Eigen::Matrix3d::Identity();
    const JointVector dq = h.partialPivLu().solve(j.transpose() * e);
    const JointVector next = clampToLimits(leg, q + dq);
    if ((next - q).squaredNorm() < 1e-30) break;
    q = next;
  }
  return q;
}

struct AnalyticSolutions {
  std::array<JointVector, 2> q;  // knee-up, coxa towards and away from the target
  int exact = -1;                // index of one reachable and inside the limits
  bool reachable = false;        // some candidate reaches (limits aside)
};

// The coxa puts the target in the leg plane either in front of its axis or,
// turned by pi, behind it (a folded leg, r < 0). Both knee-up solutions.
AnalyticSolutions solveAnalytic(const LegModel& leg, const Eigen::Vector3d& p) {
  AnalyticSolutions out;
  const double horizontal = std::hypot(p.x(), p.y());
  for (int candidate = 0; candidate < 2; ++candidate) {
    const double sign = candidate == 0 ? 1.0 : -1.0;
    const double q1 = std::atan2(sign * p.y(), sign * p.x());
    const auto planar = solvePlanar(leg.links, sign * horizontal, p.z());
    const JointVector q(q1, planar.q2, planar.q3);
    out.q[static_cast<std::size_t>(candidate)] = q;
    out.reachable = out.reachable || planar.reachable;
    if (planar.reachable && withinLimits(leg, q)) {
      out.exact = candidate;
      break;  // the usual case: the first candidate, no need for the folded one
    }
  }
  return out;
}

}  // namespace

bool reachable(const LegModel& leg, const Eigen::Vector3d& target_body) {
  if (!target_body.allFinite()) return false;
  return solveAnalytic(leg, bodyToLeg(leg) * (target_body - leg.pivot)).exact >= 0;
}

std::string_view toString(IkStatus status) {
  switch (status) {
    case IkStatus::Ok: return "ok";
    case IkStatus::OutOfReach: return "out_of_reach";
    case IkStatus::JointLimited: return "joint_limited";
    case IkStatus::InvalidTarget: return "invalid_target";
  }
  return "unknown";
}

Eigen::Vector3d tipInLegFrame(const LegModel& leg, const JointVector& q) {
  const auto& l = leg.links;
  const double r = l.coxa + l.femur * std::cos(q[1]) + l.tibia * std::cos(q[1] - q[2]);
  const double z = l.femur * std::sin(q[1]) + l.tibia * std::sin(q[1] - q[2]);
  return {r * std::cos(q[0]), r * std::sin(q[0]), z};
}

Eigen::Vector3d tipPosition(const LegModel& leg, const JointVector& q) {
  return leg.pivot + legToBody(leg) * tipInLegFrame(leg, q);
}

LegTrig::LegTrig(const JointVector& q)
    : c1(std::cos(q[0])),
      s1(std::sin(q[0])),
      c2(std::cos(q[1])),
      s2(std::sin(q[1])),
      c23(std::cos(q[1] - q[2])),
      s23(std::sin(q[1] - q[2])) {}

Eigen::Matrix3d tipJacobian(const LegModel& leg, const JointVector& q) {
  return legToBody(leg) * jacobianInLegFrame(leg, q);
}

Eigen::Matrix3d tipJacobian(const LegModel& leg, const LegTrig& trig) {
  return legToBody(leg) * jacobianInLegFrame(leg, trig);
}

void tipPositionAndJacobian(const LegModel& leg, const JointVector& q, Eigen::Vector3d& tip,
                            Eigen::Matrix3d& jacobian) {
  const auto& l = leg.links;
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c23 = std::cos(q[1] - q[2]), s23 = std::sin(q[1] - q[2]);
  const double r = l.coxa + l.femur * c2 + l.tibia * c23;
  const double z = l.femur * s2 + l.tibia * s23;
  const double dr_dq2 = -l.femur * s2 - l.tibia * s23;
  const double dz_dq2 = l.femur * c2 + l.tibia * c23;
  const double dr_dq3 = l.tibia * s23;
  const double dz_dq3 = -l.tibia * c23;
  Eigen::Matrix3d j;
  j << -r * s1, dr_dq2 * c1, dr_dq3 * c1,  //
      r * c1, dr_dq2 * s1, dr_dq3 * s1,    //
      0.0, dz_dq2, dz_dq3;
  const Eigen::Matrix3d rot = legToBody(leg);
  tip = leg.pivot + rot * Eigen::Vector3d(r * c1, r * s1, z);
  jacobian = rot * j;
}

Eigen::Vector3d tipJacobianRateTimesQd(const LegModel& leg, const LegTrig& t, const JointVector& qd) {
  // Time derivative of each Jacobian column (see jacobianInLegFrame), times q̇.
  const auto& l = leg.links;
  const double c1 = t.c1, s1 = t.s1, c2 = t.c2, s2 = t.s2, c23 = t.c23, s23 = t.s23;
  const double w1 = qd[0], w2 = qd[1], w3 = qd[2], wt = qd[1] - qd[2];
  const double r = l.coxa + l.femur * c2 + l.tibia * c23;
  const double a = -l.femur * s2 - l.tibia * s23;  // dr/dq2
  const double c = l.tibia * s23;                  // dr/dq3
  const double r_dot = a * w2 + c * w3;
  const double a_dot = -l.femur * c2 * w2 - l.tibia * c23 * wt;
  const double b_dot = -l.femur * s2 * w2 - l.tibia * s23 * wt;
  const double c_dot = l.tibia * c23 * wt;
  const double d_dot = l.tibia * s23 * wt;
  const Eigen::Vector3d col1(-r_dot * s1 - r * c1 * w1, r_dot * c1 - r * s1 * w1, 0.0);
  const Eigen::Vector3d col2(a_dot * c1 - a * s1 * w1, a_dot * s1 + a * c1 * w1, b_dot);
  const Eigen::Vector3d col3(c_dot * c1 - c * s1 * w1, c_dot * s1 + c * c1 * w1, d_dot);
  return legToBody(leg) * (col1 * w1 + col2 * w2 + col3 * w3);
}

Eigen::Vector3d tipJacobianRateTimesQd(const LegModel& leg, const JointVector& q, const JointVector& qd) {
  return tipJacobianRateTimesQd(leg, LegTrig(q), qd);
}

Eigen::Vector3d tibiaAngularVelocity(const LegModel& leg, const JointVector& q, const JointVector& qd) {
  // Pitch axis a = (sin q1, −cos q1, 0): a × d is the tibia direction d's
  // derivative in its pitch q2 − q3 (leg frame).
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const Eigen::Vector3d leg_frame(s1 * (qd[1] - qd[2]), -c1 * (qd[1] - qd[2]), qd[0]);
  return legToBody(leg) * leg_frame;
}

JointVector clampToLimits(const LegModel& leg, const JointVector& q) {
  JointVector out;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const auto& lim = leg.joints[static_cast<std::size_t>(k)];
    out[k] = std::clamp(q[k], lim.min, lim.max);
  }
  return out;
}

bool withinLimits(const LegModel& leg, const JointVector& q, double tolerance) {
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const auto& lim = leg.joints[static_cast<std::size_t>(k)];
    if (!(q[k] >= lim.min - tolerance && q[k] <= lim.max + tolerance)) return false;
  }
  return true;
}

IkResult inverseKinematics(const LegModel& leg, const Eigen::Vector3d& target_body) {
  IkResult result;
  if (!allFinite(target_body)) {
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const auto& lim = leg.joints[static_cast<std::size_t>(k)];
      result.q[k] = 0.5 * (lim.min + lim.max);
    }
    result.status = IkStatus::InvalidTarget;
    result.error = std::numeric_limits<double>::infinity();
    return result;
  }

  const Eigen::Vector3d p = bodyToLeg(leg) * (target_body - leg.pivot);
  const AnalyticSolutions analytic = solveAnalytic(leg, p);
  if (analytic.exact >= 0) {
    result.q = analytic.q[static_cast<std::size_t>(analytic.exact)];
    result.status = IkStatus::Ok;
    result.error = 0.0;  // exact up to rounding (the round-trip tests measure it)
    return result;
  }
  const bool reachable = analytic.reachable;
  std::array<JointVector, 2> starts;
  for (std::size_t c = 0; c < 2; ++c) starts[c] = clampToLimits(leg, analytic.q[c]);

  // No exact solution inside the limits: the nearest feasible point, refined
  // from both clamped candidates.
  double best_error = std::numeric_limits<double>::infinity();
  for (const auto& start : starts) {
    const JointVector q = refineWithinLimits(leg, p, start);
    const double e = (tipInLegFrame(leg, q) - p).norm();
    if (e < best_error) {
      best_error = e;
      result.q = q;
    }
  }
  result.error = (tipInLegFrame(leg, result.q) - p).norm();
  if (result.error < 1e-9) {
    result.status = IkStatus::Ok;  // a feasible exact solution exists after all
  } else {
    result.status = reachable ? IkStatus::JointLimited : IkStatus::OutOfReach;
  }
  return result;
}

VelocityStatus jointVelocities(const LegModel& leg, const JointVector& q,
                               const Eigen::Vector3d& tip_velocity_body, JointVector& qd) {
  if (!q.allFinite()) {
    qd.setZero();
    return VelocityStatus::Invalid;
  }
  return jointVelocities(tipJacobian(leg, q), tip_velocity_body, qd);
}

VelocityStatus jointVelocities(const Eigen::Matrix3d& j, const Eigen::Vector3d& tip_velocity_body,
                               JointVector& qd) {
  if (!j.allFinite() || !tip_velocity_body.allFinite()) {
    qd.setZero();
    return VelocityStatus::Invalid;
  }
  // Well away from singularities (the usual case in a tick) a direct solve;
  // below ~1 mm of tip motion per radian the exact inverse would command
  // joint rates far beyond any actuator, so damp instead (Nakamura–Hanafusa).
  constexpr double kSingularThreshold = 1e-3;  // m/rad, smallest singular value
  constexpr double kDamping = 1e-2;            // m/rad
  // |det J| = σ1 σ2 σ3 ≤ σ_min ‖J‖²: a determinant this large guarantees σ_min above threshold.
  const double scale = j.squaredNorm();
  const double det = j.determinant();
  if (std::abs(det) > 10.0 * kSingularThreshold * scale) {
    // Closed-form 3×3 inverse (adjugate over determinant): cheaper than a
    // factorisation, and exact enough this far from a singularity.
    Eigen::Matrix3d adj;
    adj.col(0) = j.row(1).cross(j.row(2)).transpose();
    adj.col(1) = j.row(2).cross(j.row(0)).transpose();
    adj.col(2) = j.row(0).cross(j.row(1)).transpose();
    qd = adj * tip_velocity_body / det;
    return VelocityStatus::Ok;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  Eigen::Vector3d inv_sigma;
  const bool near_singular = sigma[2] < kSingularThreshold;
  for (int k = 0; k < 3; ++k) {
    inv_sigma[k] = near_singular ? sigma[k] / (sigma[k] * sigma[k] + kDamping * kDamping)
                                 : 1.0 / sigma[k];
  }
  qd = svd.matrixV() * inv_sigma.asDiagonal() * svd.matrixU().transpose() * tip_velocity_body;
  return near_singular ? VelocityStatus::NearSingular : VelocityStatus::Ok;
}

}  // namespace leggo::model
