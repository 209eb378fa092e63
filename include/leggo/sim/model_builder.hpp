#pragma once
// The MuJoCo model (MJCF text), generated from the robot description — no
// dimension is restated anywhere else (its URDF: config/robot_urdf.hpp; the
// two share joint names and axes).
//
// Collision layout (contype/conaffinity bits): the ground is 1/1; the body
// box 2/1 (touches the ground); leg links 4/5 (touch the ground and other
// legs' links, not the body they hang from). Feet are spheres.

#include <string>

#include "leggo/config/robot_urdf.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/sim/plant_profile.hpp"
#include "leggo/sim/terrain.hpp"

namespace leggo::sim {

struct ModelOptions {
  // The physics step, the linkage friction, the ground's time constant and
  // impedance ratio come from the plant profile (applyPlant); buildMjcf
  // refuses a zero step.
  double timestep = 0.0;           ///< s, physics step
  bool leg_collisions = true;      ///< legs can hit each other
  double payload = 0.0;            ///< kg carried on the body
  Eigen::Vector3d payload_position = Eigen::Vector3d::Zero();  ///< m, body frame; zero: at the body's centre of mass
  double joint_damping = 0.0;      ///< N·m·s/rad, linkage viscous friction
  double joint_frictionloss = 0.0; ///< N·m, linkage Coulomb friction
  double ground_timeconst = 0.0;   ///< s, MuJoCo solref time constant of firm ground
  double impratio = 1.0;           ///< MuJoCo's friction-to-normal contact impedance ratio
  /// For use outside leggo (`leggo model --mjcf`): a torque motor per joint
  /// (the joint's peak torque as its range), joint position and velocity
  /// sensors, a `stand` keyframe with the feet on the ground, and the text
  /// indented one element per line. The simulator applies its SEA torques
  /// itself and needs none of it.
  bool standalone = false;
};

/// Set what the plant profile decides: physics step, the linkages' friction,
/// the ground's contact time constant and friction-to-normal impedance ratio.
void applyPlant(const PlantProfile& plant, ModelOptions& options);

/// MJCF of the robot on the terrain. The heightfield's heights are not in the
/// text (MuJoCo 2.2 fills them through mjModel::hfield_data after loading).
std::string buildMjcf(const model::RobotModel& robot, const TerrainSpec& terrain, const Heightfield& field,
                      const ModelOptions& options);

/// MJCF or URDF text indented one element per line (XML from these builders:
/// no comments, no text content).
std::string indentXml(const std::string& xml);


}  // namespace leggo::sim
