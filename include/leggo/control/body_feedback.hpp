#pragma once
// Body feedback of the closed-loop controller (virtual model control): a
// body wrench from the state estimate, added to what the stance force solver
// asks of the stance feet, so that the low leg impedance the series springs
// allow still holds the body level, at its height and on speed.
//   force  (world, then body frame)
//          z:  Kh (h_des − h) − Dh v_z, h the body's height above the
//              stance feet (their mean, a foot's radius below their centres);
//          xy: Kv (v_cmd − v), v_cmd the commanded twist turned to the world
//              by the estimated heading;
//   moment (body frame)
//          roll and pitch: Ka (z_b × n_b) − Da ω_xy, z_b × n_b the axis
//              and sine of the tilt that would bring the body's z to n_b:
//              the vertical (level), or the walk plane's normal on a slope
//              the body poses to (locomotion/walk_plane.hpp);
//          yaw: Dy (ω_cmd − ω_z);
//   gravity in the body frame from the estimated attitude.
// Core layer: pure functions of their inputs, no allocation.

#include <Eigen/Core>

#include "leggo/control/state_estimator.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::control {

struct BodyFeedbackParams {
  // From config/controller.yaml's body_feedback section (no defaults here).
  double height_stiffness = 0.0;    ///< N/m
  double height_damping = 0.0;      ///< N·s/m
  double velocity_gain = 0.0;       ///< N·s/m, horizontal velocity error to force
  double attitude_stiffness = 0.0;  ///< N·m/rad
  double attitude_damping = 0.0;    ///< N·m·s/rad
  double yaw_rate_gain = 0.0;       ///< N·m·s/rad
};

/// What the body feedback adds to the stance force solver's task.
struct BodyWrench {
  Eigen::Vector3d gravity{0.0, 0.0, -model::kGravity};  ///< m/s², body frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, body frame, beyond m (a − g)
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< N·m about the CoM, body frame
};

/// `height` is the body's measured height above its stance feet and
/// `target_height` the one it should hold, m; `command` the twist walked
/// (body frame); `posed_normal` where the body's z should point, in the
/// level frame of the estimated attitude (locomotion/walk_plane.hpp; unit
/// z holds the body level).
BodyWrench bodyFeedback(const BodyFeedbackParams& params, const BodyEstimate& estimate, double height,
                        double target_height, const trajectory::Twist& command, const Eigen::Vector3d& posed_normal);

}  // namespace leggo::control
