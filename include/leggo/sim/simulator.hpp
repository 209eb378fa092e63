#pragma once
// The MuJoCo plant: Bruce on a terrain, driven through the series elastic
// actuator model, sensed through noisy joint encoders, SEA torque and a
// 100 Hz IMU. Ground truth (body pose and twist, foot contacts and contact
// forces) is available for logs and metrics; the paper-faithful controller
// never sees it.

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"
#include "leggo/sim/delay_line.hpp"
#include "leggo/sim/imu_model.hpp"
#include "leggo/sim/fault.hpp"
#include "leggo/sim/gaussian_noise.hpp"
#include "leggo/sim/joint_encoder.hpp"
#include "leggo/sim/model_builder.hpp"
#include "leggo/sim/model_error.hpp"
#include "leggo/sim/plant_profile.hpp"
#include "leggo/sim/sea_actuator.hpp"
#include "leggo/sim/terrain.hpp"

namespace leggo::sim {

class SimError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Standard deviations of the sensor noise (and IMU biases), SI units.
struct NoiseSpec {
  double joint_position = 0.0;   ///< rad
  double joint_velocity = 0.0;   ///< rad/s
  double joint_torque = 0.0;     ///< N·m
  double imu_orientation = 0.0;  ///< rad, per axis
  double imu_gyro = 0.0;         ///< rad/s
  double imu_accel = 0.0;        ///< m/s²
  double imu_gyro_bias = 0.0;    ///< rad/s, drawn once per run
  double imu_accel_bias = 0.0;   ///< m/s², drawn once per run
};

struct SimOptions {
  ModelOptions model;
  PlantProfile plant;  ///< actuators, latency, encoders, joint friction (default: the ideal plant)
  double control_rate = 0.0;    ///< Hz, the controller file's control_rate; the physics step must divide its period
  NoiseSpec noise;
  /// Three independent draws: the sensor noise (`seed`), the model error
  /// of the plant profile (`plant_seed`: masses, springs, friction) and the
  /// terrain's rocks and undulation (`terrain_seed`). A scenario sets the
  /// last two to `seed` unless it names them.
  std::uint64_t seed = 1;
  std::uint64_t plant_seed = 1;
  std::uint64_t terrain_seed = 1;
};

struct GroundTruth {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< body frame origin, world, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< world, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< body frame, rad/s
  std::array<Eigen::Vector3d, model::kNumLegs> tip;            ///< foot centres in the body frame
  std::array<bool, model::kNumLegs> contact{};
  std::array<double, model::kNumLegs> normal_force{};          ///< N, foot–ground
  /// The foot pressed on a face of the ground (a riser, a rock's side): a
  /// contact of more than kFaceForce whose normal is over 45° from the vertical.
  std::array<bool, model::kNumLegs> face_contact{};
  /// Any part of the robot touches a tunnel's wall.
  bool wall_contact = false;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               ///< the whole robot's centre of mass, world, m
};

class Simulator {
 public:
  /// `robot` is the description the controller uses; the simulated robot is
  /// it with the plant profile's model error drawn from the seed.
  Simulator(const model::RobotModel& robot, const TerrainSpec& terrain, const SimOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Put the robot at rest in the given joint posture with its lowest foot
  /// just touching the ground under it.
  void reset(const plant::JointVector& q);

  /// The sensors as the controller sees them now: noise, encoder
  /// quantization and the profile's sensing delay applied (the IMU sample is
  /// held between its 100 Hz updates). Call once per control tick.
  const plant::PlantState& sense();

  /// One control period: the command (after the profile's actuation delay)
  /// through the SEAs, physics substeps.
  void step(const plant::JointCommand& command);

  GroundTruth truth() const;
  double time() const { return data_->time; }
  const std::array<SeaActuator, plant::kNumJoints>& actuators() const { return sea_; }
  const plant::JointVector& appliedTorque() const { return applied_; }
  /// What the seed drew for this plant (model error), and the ground's μ.
  const PlantDraw& plantDraw() const { return draw_; }
  double groundFriction() const { return terrain_.friction; }
  /// An external force on the body at its centre of mass, world frame, N,
  /// held until changed (pushes).
  void setBodyForce(const Eigen::Vector3d& force);
  /// The faults this run injects (fault.hpp), each from its time on; replaces
  /// any set before. The controller is not told.
  void setFaults(const Faults& faults);
  double stepWallSeconds() const { return step_wall_; }  ///< spent inside mj_step so far
  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  const Heightfield& heightfield() const { return field_; }
  /// The SLAM payload's pose as delivered by now (valid false without a payload).
  const SlamPose& slamPose() const { return slam_.output(); }
  /// The lidar's latest scan of the ground as delivered (stamp -1 without a
  /// scanner or before its first), and whether sense() delivered it this tick.
  const plant::HeightScan& heightScan() const { return scanner_.output(); }
  bool heightScanFresh() const { return scan_fresh_; }
  /// Ground height under a world (x, y), m.
  double groundHeight(double x, double y) const;

 private:
  SimOptions options_;
  PlantDraw draw_;
  model::RobotModel robot_;  // the plant's: the description with the draw applied
  TerrainSpec terrain_;
  Heightfield field_;
  std::vector<ProfilePiece> profile_;  // the features' ground level along x
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int substeps_ = 2;
  std::array<SeaActuator, plant::kNumJoints> sea_;
  plant::JointVector applied_ = plant::JointVector::Zero();
  std::array<int, model::kNumLegs> foot_geom_{};
  std::array<int, model::kNumLegs> tip_site_{};
  std::vector<char> wall_geom_;  // per geom: a tunnel's wall (its name starts with tunnel_wall)
  int body_id_ = -1, imu_quat_adr_ = -1, imu_gyro_adr_ = -1, imu_accel_adr_ = -1;
  plant::PlantState measure();
  // Injected faults, and what each captured when it began (the frozen
  // reading, the locked angle).
  struct FaultState {
    Fault fault;
    bool begun = false;
    double held = 0.0;
  };
  std::vector<FaultState> faults_;
  plant::JointVector reading_ = plant::JointVector::Zero();  // the SEA torque the drives report, N·m
  double faultedTorque(const FaultState& f, int k, double command, double dt);

  DelayLine<plant::PlantState, kMaxDelayTicks> sensing_delay_;
  DelayLine<plant::JointVector, kMaxDelayTicks> actuation_delay_;
  plant::PlantState sensed_;  // the newest measurement (holds the IMU sample between updates)
  std::array<JointEncoder, plant::kNumJoints> encoders_;
  int ticks_since_imu_ = 0;
  int ticks_per_imu_ = 8;
  double heading_drift_ = 0.0;  ///< rad, the IMU's heading error so far
  GaussianNoise gauss_;
  std::optional<ImuModel> imu_;  // a datasheet IMU (plant profile imu.model); none: white noise or perfect
  SlamPoseStream slam_;          // the payload's poses (never valid when the profile has no slam)
  HeightScanner scanner_;        // the lidar's ground scans (none when the profile has no height_scan)
  bool scan_fresh_ = false;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
  double step_wall_ = 0.0;
};

/// SEA parameters of joint k of a leg, from the robot description.
SeaParams seaParams(const model::RobotModel& robot, int joint);

}  // namespace leggo::sim
