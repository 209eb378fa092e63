#include "leggo/control/leg_dynamics.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace leggo::control {
namespace {

// Joint axes in their own link frames: coxa yaw about z, femur pitch about
// −y (positive lifts), tibia pitch about +y (positive folds down). A vector
// v in link i's frame is R_i v in the frame before it, R_i the rotation by
// q_i about its axis; the helpers apply R_iᵀ and R_i without forming them
// (the coxa's R_1 is never needed: its load goes no further than the body).
Eigen::Vector3d intoCoxa(double c, double s, const Eigen::Vector3d& v) {  // R_z(q)ᵀ v
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}
// About the axis σ·y (σ = −1 femur, +1 tibia): R = R_y(σq), cos σq = c, sin σq = σs.
Eigen::Vector3d intoPitch(double c, double s, const Eigen::Vector3d& v) {  // R_y(θ)ᵀ v, sin θ = s
  return {c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z()};
}
Eigen::Vector3d outOfPitch(double c, double s, const Eigen::Vector3d& v) {  // R_y(θ) v
  return {c * v.x() + s * v.z(), v.y(), -s * v.x() + c * v.z()};
}

// A link's net force and its moment about its centre of mass (Newton,
// Euler) from its angular velocity and acceleration and its joint's linear
// acceleration, all in its own frame.
struct Load {
  Eigen::Vector3d force, moment;
};
Load netLoad(const model::LinkInertia& l, const Eigen::Vector3d& w, const Eigen::Vector3d& al,
             const Eigen::Vector3d& a) {
  const Eigen::Vector3d a_com = a + al.cross(l.com) + w.cross(w.cross(l.com));
  const Eigen::Vector3d iw = l.inertia.cwiseProduct(w);
  return {l.mass * a_com, l.inertia.cwiseProduct(al) + w.cross(iw)};
}

}  // namespace

LegDynamics::LegDynamics(const model::LegModel& leg, const Eigen::Vector3d& gravity_body)
    : links_(leg.inertia),
      coxa_(leg.links.coxa),
      femur_(leg.links.femur),
      gravity_leg_(model::bodyToLeg(leg) * gravity_body) {}

void LegDynamics::torques(const model::JointVector& q, const model::JointVector& qd,
                          const model::JointVector& qdd, model::JointVector& tau) const {
  const Eigen::Vector3d z1(0, 0, 1), z2(0, -1, 0), z3(0, 1, 0);
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = -std::sin(q[1]);  // rotation by −q2 about y
  const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const Eigen::Vector3d p2(coxa_, 0, 0), p3(femur_, 0, 0);

  // Outward: each link's angular velocity and acceleration and its joint's
  // linear acceleration, in its own frame; the base accelerates at −g, which
  // puts gravity into every link's force.
  const Eigen::Vector3d a0 = -gravity_leg_;
  const Eigen::Vector3d w1 = z1 * qd[0];
  const Eigen::Vector3d al1 = z1 * qdd[0];
  const Eigen::Vector3d a1 = intoCoxa(c1, s1, a0);

  const Eigen::Vector3d w2_in = intoPitch(c2, s2, w1);
  const Eigen::Vector3d w2 = w2_in + z2 * qd[1];
  const Eigen::Vector3d al2 = intoPitch(c2, s2, al1) + z2 * qdd[1] + w2_in.cross(z2 * qd[1]);
  const Eigen::Vector3d a2 = intoPitch(c2, s2, a1 + al1.cross(p2) + w1.cross(w1.cross(p2)));

  const Eigen::Vector3d w3_in = intoPitch(c3, s3, w2);
  const Eigen::Vector3d w3 = w3_in + z3 * qd[2];
  const Eigen::Vector3d al3 = intoPitch(c3, s3, al2) + z3 * qdd[2] + w3_in.cross(z3 * qd[2]);
  const Eigen::Vector3d a3 = intoPitch(c3, s3, a2 + al2.cross(p3) + w2.cross(w2.cross(p3)));

  const Load l1 = netLoad(links_[0], w1, al1, a1);
  const Load l2 = netLoad(links_[1], w2, al2, a2);
  const Load l3 = netLoad(links_[2], w3, al3, a3);

  // Inward: what each joint carries, the outer links' loads turned back into
  // its frame; the torque is the moment about its axis.
  const Eigen::Vector3d f3 = l3.force;
  const Eigen::Vector3d n3 = l3.moment + links_[2].com.cross(l3.force);
  const Eigen::Vector3d f3_in2 = outOfPitch(c3, s3, f3);
  const Eigen::Vector3d f2 = l2.force + f3_in2;
  const Eigen::Vector3d n2 = l2.moment + outOfPitch(c3, s3, n3) + links_[1].com.cross(l2.force) + p3.cross(f3_in2);
  const Eigen::Vector3d f2_in1 = outOfPitch(c2, s2, f2);
  const Eigen::Vector3d n1 = l1.moment + outOfPitch(c2, s2, n2) + links_[0].com.cross(l1.force) + p2.cross(f2_in1);
  tau[0] = n1.dot(z1);
  tau[1] = n2.dot(z2);
  tau[2] = n3.dot(z3);
}

}  // namespace leggo::control
