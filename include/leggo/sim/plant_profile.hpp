#pragma once
// What the simulated plant is like beyond the robot description: how the
// series elastic actuators behave, how late sensing and commands are, what
// the encoders resolve, the joints' friction, and how far the simulated robot
// may differ from the description the controller uses (config/plants/*.yaml,
// README "Plant profiles"). `ideal` is the plant of the paper's equations;
// `realistic` is the default for every shipped scenario.

#include <string>

#include "leggo/sim/imu_model.hpp"
#include "leggo/sim/height_scanner.hpp"
#include "leggo/sim/slam_pose.hpp"
#include "leggo/sim/two_mass_sea.hpp"

namespace leggo::sim {

enum class ActuatorModel { FirstOrder, TwoMass };

/// Ranges around the description the controller uses; each run's seed draws
/// the plant within them (model_error.hpp). Zero: no error.
struct ModelErrorSpec {
  double body_mass = 0.0;        ///< ± fraction of the body's mass
  double com = 0.0;              ///< ± m, body centre of mass, per horizontal axis
  double com_height = 0.0;       ///< ± m, body centre of mass, vertical
  double link_mass = 0.0;        ///< ± fraction of each link's mass
  double inertia = 0.0;          ///< ± fraction of each body's and link's inertia
  double spring = 0.0;           ///< ± fraction of each SEA's spring stiffness
  double joint_friction = 0.0;   ///< ± fraction of each joint's linkage friction (Coulomb and viscous)
  double ground_friction = 0.0;  ///< ± fraction of the terrain's foot–ground μ (its mean: the scenario's)
};

/// Filled by the loader from a profile file (plant_loader.hpp); nothing here
/// restates a file's values: a default-constructed profile has zero rates,
/// which the Simulator refuses (tests load config/plants/ideal.yaml).
struct PlantProfile {
  std::string name;
  std::string source;  ///< the file it came from, for messages
  ActuatorModel actuator = ActuatorModel::FirstOrder;
  TwoMassSeaParams two_mass;  ///< when actuator is TwoMass (force and speed limits: the robot's)
  int sensing_delay = 0;      ///< control ticks between a measurement and the controller reading it
  int actuation_delay = 0;    ///< control ticks between a command and the drives taking it
  ImuSpec imu;                ///< the body's IMU (its rate: imu.rate, Hz)
  SlamSpec slam;              ///< the SLAM payload's pose output (rate 0: none)
  HeightScanSpec height_scan; ///< the lidar's scan of the ground (rate 0: none)
  int encoder_bits = 0;       ///< absolute encoder resolution per turn; 0: exact angle
  double velocity_filter = 0.0;  ///< Hz, first-order filter on encoder differences; 0: true velocity
  double joint_coulomb = 0.0;    ///< N·m, friction in each joint's linkage
  double joint_viscous = 0.0;    ///< N·m·s/rad
  double physics_rate = 0.0;     ///< Hz, MuJoCo steps per second (a whole number per control tick)
  double ground_time_constant = 0.0;  ///< s, MuJoCo solref time constant of firm ground
  /// MuJoCo's `impratio`: how much stiffer the contacts' friction is than
  /// their normal; at 1 a foot loaded below its friction limit still creeps.
  double ground_impratio = 1.0;
  ModelErrorSpec model_error;
  // The drives' own watchdog, for `leggo sim-driver` (hardware/drive_watchdog.hpp).
  double drive_command_timeout = 0.0;  ///< s without a command before the drives damp the joints
  double drive_damping = 0.0;          ///< N·m·s/rad, the drives' damping then
};

/// Longest configurable delay, in control ticks (a 10 ms loop at 800 Hz).
inline constexpr int kMaxDelayTicks = 8;

}  // namespace leggo::sim
