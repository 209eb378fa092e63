#include "leggo/control/body_feedback.hpp"

#include <cmath>

#include "leggo/locomotion/walk_plane.hpp"
#include "leggo/model/heading.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::control {

BodyWrench bodyFeedback(const BodyFeedbackParams& p, const BodyEstimate& e, double height, double target_height,
                        const trajectory::Twist& command, const Eigen::Vector3d& posed_normal) {
  BodyWrench w;
  const Eigen::Matrix3d r = e.orientation.toRotationMatrix();
  const Eigen::Vector3d up = r.transpose() * Eigen::Vector3d::UnitZ();  // body frame
  w.gravity = -model::kGravity * up;
  // The commanded velocity in the world: the twist along the estimated heading.
  const double heading = model::headingOf(e.orientation);
  const double c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector3d v_cmd(c * command.vx - s * command.vy, s * command.vx + c * command.vy, 0.0);
  Eigen::Vector3d force_world;
  force_world.head<2>() = p.velocity_gain * (v_cmd - e.velocity).head<2>();
  force_world.z() = p.height_stiffness * (target_height - height) - p.height_damping * e.velocity.z();
  w.force = r.transpose() * force_world;
  // Where the body's z should point, body frame: the vertical itself when
  // level (not its round trip through the level frame's rotation).
  const Eigen::Vector3d target_up =
      posed_normal == Eigen::Vector3d::UnitZ() ? up : Eigen::Vector3d(locomotion::levelFromBody(up).transpose() * posed_normal);
  const Eigen::Vector3d tilt = Eigen::Vector3d::UnitZ().cross(target_up);  // body frame: sin(tilt) × axis
  w.moment.head<2>() = p.attitude_stiffness * tilt.head<2>() - p.attitude_damping * e.angular_velocity.head<2>();
  w.moment.z() = p.yaw_rate_gain * (command.wz - e.angular_velocity.z());
  return w;
}

}  // namespace leggo::control
