#include "leggo/control/kdl_leg_dynamics.hpp"

#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

namespace leggo::control {
namespace {

// KDL's recursive Newton–Euler works in each segment's tip frame
// (pose(q) = joint(q) · f_tip), so the inertia must be given there: our link
// frames sit at the joint, the tip `length` further along x.
KDL::RigidBodyInertia inertiaOf(const model::LinkInertia& link, double length) {
  const Eigen::Vector3d& i = link.inertia;
  return KDL::RigidBodyInertia(link.mass, KDL::Vector(link.com.x() - length, link.com.y(), link.com.z()),
                               KDL::RotationalInertia(i.x(), i.y(), i.z(), 0.0, 0.0, 0.0));
}

}  // namespace

KDL::Chain legChain(const model::LegModel& leg) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("mount", KDL::Joint(KDL::Joint::None),
                                KDL::Frame(KDL::Rotation::RotZ(leg.mountYaw()),
                                           KDL::Vector(leg.pivot.x(), leg.pivot.y(), leg.pivot.z()))));
  appendLegSegments(chain, leg);
  return chain;
}

void appendLegSegments(KDL::Chain& chain, const model::LegModel& leg) {
  // Coxa yaw about z -> femur pitch (positive lifts: about −y) -> tibia
  // pitch (positive folds down: about +y), each with its link's inertia.
  const KDL::Vector origin(0, 0, 0);
  chain.addSegment(KDL::Segment("coxa", KDL::Joint("coxa", origin, KDL::Vector(0, 0, 1), KDL::Joint::RotAxis),
                                KDL::Frame(KDL::Vector(leg.links.coxa, 0, 0)), inertiaOf(leg.inertia[0], leg.links.coxa)));
  chain.addSegment(KDL::Segment("femur", KDL::Joint("femur", origin, KDL::Vector(0, -1, 0), KDL::Joint::RotAxis),
                                KDL::Frame(KDL::Vector(leg.links.femur, 0, 0)), inertiaOf(leg.inertia[1], leg.links.femur)));
  chain.addSegment(KDL::Segment("tibia", KDL::Joint("tibia", origin, KDL::Vector(0, 1, 0), KDL::Joint::RotAxis),
                                KDL::Frame(KDL::Vector(leg.links.tibia, 0, 0)), inertiaOf(leg.inertia[2], leg.links.tibia)));
}

namespace {
// The solver's chain starts at the coxa pivot, in the leg frame: the fixed
// mount adds nothing to joint torques but a frame product per call, so
// gravity is turned into the leg frame instead.
KDL::Chain chainFromPivot(const model::LegModel& leg) {
  KDL::Chain chain;
  appendLegSegments(chain, leg);
  return chain;
}
KDL::Vector gravityInLegFrame(const model::LegModel& leg, const Eigen::Vector3d& g) {
  const Eigen::Vector3d in_leg = model::bodyToLeg(leg) * g;
  return KDL::Vector(in_leg.x(), in_leg.y(), in_leg.z());
}
}  // namespace

KdlLegDynamics::KdlLegDynamics(const model::LegModel& leg, const Eigen::Vector3d& gravity_body)
    : chain_(chainFromPivot(leg)),
      solver_(std::make_unique<KDL::ChainIdSolver_RNE>(chain_, gravityInLegFrame(leg, gravity_body))),
      q_(3),
      qd_(3),
      qdd_(3),
      tau_(3),
      external_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {}

bool KdlLegDynamics::torques(const model::JointVector& q, const model::JointVector& qd,
                          const model::JointVector& qdd, model::JointVector& tau) {
  for (unsigned k = 0; k < 3; ++k) {
    q_(k) = q[k];
    qd_(k) = qd[k];
    qdd_(k) = qdd[k];
  }
  if (solver_->CartToJnt(q_, qd_, qdd_, external_, tau_) < 0) {
    tau.setZero();
    return false;
  }
  for (unsigned k = 0; k < 3; ++k) tau[k] = tau_(k);
  return true;
}

}  // namespace leggo::control
