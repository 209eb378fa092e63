#pragma once
// The immutable description of a hexapod: geometry, mass properties and limits.
// Built once (from config/robots/*.yaml by leggo_config) and then only read;
// every algorithm takes it by const reference.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace leggo::model {

inline constexpr int kNumLegs = 6;
/// Standard gravity, m/s² — the one value the controller, its solver, the
/// simulator's MuJoCo model and the metrics all use.
inline constexpr double kGravity = 9.81;
inline constexpr int kJointsPerLeg = 3;

// Legs are named by place: front/middle/rear, left/right.
enum class LegId : std::uint8_t { FL = 0, ML, RL, FR, MR, RR };
inline constexpr std::array<std::string_view, kNumLegs> kLegNames = {"FL", "ML", "RL",
                                                                     "FR", "MR", "RR"};
inline constexpr std::array<std::string_view, kJointsPerLeg> kJointNames = {"coxa", "femur",
                                                                            "tibia"};

// Where a leg sits along the body (leg index % 3); the YAML gives one entry
// per row and the left/right pair is mirrored from it.
inline constexpr std::array<std::string_view, 3> kRowNames = {"front", "middle", "rear"};

constexpr bool isLeft(int leg) { return leg < 3; }

struct JointSpec {
  double min = 0.0;                ///< rad, lower position limit
  double max = 0.0;                ///< rad, upper position limit
  double peak_torque = 0.0;        ///< N·m (paper Table III)
  double continuous_torque = 0.0;  ///< N·m (paper Table III)
  /// rad/s (paper Table III), kept to be compared: the joint's speed limit
  /// is the actuator's envelope (joint_speed_envelope.hpp).
  double paper_max_speed = 0.0;
};

struct LinkLengths {
  double coxa = 0.0;   ///< m, coxa pivot axis to femur pivot axis
  double femur = 0.0;  ///< m, femur pivot to tibia pivot
  double tibia = 0.0;  ///< m, tibia pivot to foot centre
};

/// Rigid-body properties of one link, in that link's frame (x along the link).
struct LinkInertia {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  ///< kg·m², principal, about com
};

/// Everything the kinematics of one leg needs, self-contained so that a leg
/// algorithm never has to reach back into the robot.
struct LegModel {
  LegId id = LegId::FL;
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< coxa pivot in the body frame, m
  LinkLengths links;
  std::array<JointSpec, kJointsPerLeg> joints;
  std::array<LinkInertia, kJointsPerLeg> inertia;  ///< coxa, femur, tibia
  Eigen::Vector3d nominal_foothold = Eigen::Vector3d::Zero();  ///< foot centre, body frame, m

  /// Heading of the leg frame's x axis (coxa zero) in the body, rad. Its
  /// cosine and sine are kept with it: every kinematics call needs them.
  void setMountYaw(double yaw);
  double mountYaw() const { return mount_yaw_; }
  double mountCos() const { return mount_cos_; }
  double mountSin() const { return mount_sin_; }

 private:
  double mount_yaw_ = 0.0;
  double mount_cos_ = 1.0;
  double mount_sin_ = 0.0;
};

struct ActuatorSpec {
  double peak_force = 0.0;        ///< N (paper Table II)
  double continuous_force = 0.0;  ///< N (paper Table II)
  double max_linear_speed = 0.0;  ///< m/s (paper Table II)
  double force_bandwidth = 0.0;   ///< Hz, closed force loop (first order)
  double mount_distance = 0.0;    ///< m, joint axis to the actuator's fixed end (linkage side a)
  double thermal_time_constant = 0.0;  ///< s, first-order winding temperature
  double armature = 0.0;          ///< kg·m², reflected inertia at each joint
  double force_constant = 0.0;    ///< N/A, actuator force per unit of motor current (through the screw)
  double winding_resistance = 0.0;  ///< Ω, the motor's, that the current's copper loss is dissipated in
};

/// The paper's overall figures, kept to be compared with what the model implies.
struct PaperFigures {
  double body_length = 0.0;            ///< m, L_B
  double stance_width = 0.0;           ///< m, W_B
  double body_height = 0.0;            ///< m, H_B
  double stance_overall_height = 0.0;  ///< m, H_S
  double workspace_length = 0.0;       ///< m, designed tip workspace per leg
  double kinematic_top_speed = 0.0;    ///< m/s, tripod
  double design_speed = 0.0;           ///< m/s
};

struct BodySpec {
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();    ///< m, collision/inertia box
  Eigen::Vector3d box_centre = Eigen::Vector3d::Zero();  ///< m, body frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< m, body frame
  double mass = 0.0;  ///< kg, derived: total with battery minus the legs
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  ///< kg·m², principal, solid box, derived
};

struct MassSpec {
  double with_battery = 0.0;     ///< kg, whole robot
  double without_battery = 0.0;  ///< kg, whole robot
  double payload = 0.0;          ///< kg, nominal payload
  double payload_max = 0.0;      ///< kg
};

struct RobotModel {
  std::string name;
  std::string source;  ///< file it was loaded from, for messages
  MassSpec mass;
  BodySpec body;
  ActuatorSpec actuator;
  PaperFigures paper;
  double foot_radius = 0.0;       ///< m
  double link_radius = 0.0;       ///< m, the links' (rod) radius
  double stance_height = 0.0;     ///< m, body frame origin above flat ground
  double neighbour_buffer = 0.0;  ///< m, clearance kept between neighbouring tip workspaces
  std::array<LegModel, kNumLegs> legs;

  const LegModel& leg(LegId id) const { return legs[static_cast<std::size_t>(id)]; }
  /// Mass of one leg's three links, kg.
  double legMass() const;
  /// Total mass of body plus legs, kg (equals mass.with_battery by construction).
  double totalMass() const;
};

}  // namespace leggo::model
