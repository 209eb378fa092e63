#include "leggo/sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "leggo/config/config_error.hpp"
#include "leggo/model/heading.hpp"
#include "leggo/sim/mujoco_warnings.hpp"

namespace leggo::sim {
namespace {

mjModel* loadFromText(const std::string& xml, const std::string& robot_file) {
  captureMujocoWarnings();  // never a stray MUJOCO_LOG.TXT in the user's folder
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "robot.xml", static_cast<int>(xml.size())) != 0) {
    throw SimError("MuJoCo: cannot make the model file in the VFS");
  }
  const int i = mj_findFileVFS(vfs.get(), "robot.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML("robot.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  // The model is generated from the robot description, so that is the file
  // to fix: name it (a bad-input error, exit 2), with MuJoCo's own words.
  if (m == nullptr) {
    throw config::ConfigError(robot_file, 0, "",
                              std::string("MuJoCo rejects the model built from this robot description: ") + error);
  }
  return m;
}

std::array<SeaActuator, plant::kNumJoints> makeActuators(const model::RobotModel& robot, const PlantProfile& plant,
                                                        const PlantDraw& draw) {
  auto make = [&](std::size_t j) {
    SeaParams p = seaParams(robot, static_cast<int>(j % 3));
    p.model = plant.actuator;
    p.two_mass = plant.two_mass;
    p.two_mass.spring_stiffness *= draw.spring_scale[j];
    return SeaActuator(p);
  };
  return {make(0), make(1), make(2), make(3), make(4), make(5), make(6), make(7), make(8),
          make(9), make(10), make(11), make(12), make(13), make(14), make(15), make(16), make(17)};
}

std::array<JointEncoder, plant::kNumJoints> makeEncoders(const PlantProfile& plant, double rate) {
  const JointEncoder e(plant.encoder_bits, plant.velocity_filter, rate);
  std::array<JointEncoder, plant::kNumJoints> out{e, e, e, e, e, e, e, e, e, e, e, e, e, e, e, e, e, e};
  return out;
}

}  // namespace

SeaParams seaParams(const model::RobotModel& robot, int joint) {
  SeaParams p;
  p.peak_force = robot.actuator.peak_force;
  p.continuous_force = robot.actuator.continuous_force;
  p.max_linear_speed = robot.actuator.max_linear_speed;
  p.bandwidth = robot.actuator.force_bandwidth;
  p.linkage = model::ActuatorLinkage::of(robot, 0, joint);
  p.thermal_time_constant = robot.actuator.thermal_time_constant;
  p.force_constant = robot.actuator.force_constant;
  p.winding_resistance = robot.actuator.winding_resistance;
  return p;
}

namespace {

// A default-constructed PlantProfile holds no values (plant_profile.hpp),
// nor does SimOptions a control rate: refuse them before anything divides
// by their rates.
const SimOptions& requireLoadedPlant(const SimOptions& options) {
  if (!(options.control_rate > 0.0)) {
    throw SimError("SimOptions.control_rate is " + std::to_string(options.control_rate) +
                   " Hz: set the controller file's control_rate");
  }
  const PlantProfile& p = options.plant;
  if (!(p.physics_rate > 0.0) || !(p.imu.rate > 0.0) || !(p.ground_time_constant > 0.0)) {
    throw SimError("SimOptions.plant holds no plant profile (physics rate " + std::to_string(p.physics_rate) +
                   " Hz, IMU rate " + std::to_string(p.imu.rate) + " Hz): load one of config/plants/*.yaml");
  }
  return options;
}

}  // namespace

Simulator::Simulator(const model::RobotModel& robot, const TerrainSpec& terrain, const SimOptions& options)
    : options_(requireLoadedPlant(options)),
      draw_(drawPlant(options.plant.model_error, options.plant_seed)),
      robot_(perturbedRobot(robot, draw_)),
      terrain_(terrain),
      sea_(makeActuators(robot_, options.plant, draw_)),
      sensing_delay_(options.plant.sensing_delay),
      actuation_delay_(options.plant.actuation_delay),
      encoders_(makeEncoders(options.plant, options.control_rate)),
      gauss_(options.seed),
      slam_(options.plant.slam, options.seed),
      scanner_(options.plant.height_scan, options.seed) {
  terrain_.friction *= draw_.ground_friction_scale;
  field_ = buildHeightfield(terrain, options.terrain_seed);
  profile_ = groundProfile(terrain_.features, terrain_.profileBegin(), terrain_.profileEnd());
  applyPlant(options.plant, options_.model);
  model_ = loadFromText(buildMjcf(robot_, terrain_, field_, options_.model), robot.source);
  if (field_.rows > 0) {
    const int id = mj_name2id(model_, mjOBJ_HFIELD, "terrain");
    const double scale = model_->hfield_size[4 * id + 2];
    // MuJoCo's rows run along y, columns along x, both from the negative end.
    for (int k = 0; k < field_.rows * field_.cols; ++k) {
      model_->hfield_data[model_->hfield_adr[id] + k] =
          static_cast<float>(static_cast<double>(field_.height[static_cast<std::size_t>(k)]) / scale);
    }
  }
  // Each joint's linkage friction as drawn (the MJCF gives them all the profile's).
  for (int k = 0; k < plant::kNumJoints; ++k) {
    const double scale = draw_.joint_friction_scale[static_cast<std::size_t>(k)];
    model_->dof_frictionloss[6 + k] *= scale;
    model_->dof_damping[6 + k] *= scale;
  }
  data_ = mj_makeData(model_);
  const double period = 1.0 / options.control_rate;
  substeps_ = static_cast<int>(std::lround(period / model_->opt.timestep));
  if (substeps_ < 1 || std::abs(substeps_ * model_->opt.timestep - period) > 1e-9) {
    throw SimError("the physics step must divide the control period");
  }
  ticks_per_imu_ = std::max(1, static_cast<int>(std::lround(options.control_rate / options.plant.imu.rate)));
  const auto& plant = options.plant;
  if (plant.sensing_delay < 0 || plant.sensing_delay > kMaxDelayTicks || plant.actuation_delay < 0 ||
      plant.actuation_delay > kMaxDelayTicks) {
    throw SimError("plant profile: delays must be 0 to " + std::to_string(kMaxDelayTicks) + " ticks");
  }
  body_id_ = mj_name2id(model_, mjOBJ_BODY, "body");
  for (int i = 0; i < model::kNumLegs; ++i) {
    const std::string leg(model::kLegNames[static_cast<std::size_t>(i)]);
    foot_geom_[static_cast<std::size_t>(i)] = mj_name2id(model_, mjOBJ_GEOM, (leg + "_foot").c_str());
    tip_site_[static_cast<std::size_t>(i)] = mj_name2id(model_, mjOBJ_SITE, (leg + "_tip").c_str());
  }
  wall_geom_.assign(static_cast<std::size_t>(model_->ngeom), 0);
  for (int g = 0; g < model_->ngeom; ++g) {
    const char* name = mj_id2name(model_, mjOBJ_GEOM, g);
    if (name != nullptr && std::string_view(name).starts_with("tunnel_wall")) wall_geom_[static_cast<std::size_t>(g)] = 1;
  }
  auto sensor = [&](const char* name) { return model_->sensor_adr[mj_name2id(model_, mjOBJ_SENSOR, name)]; };
  imu_quat_adr_ = sensor("imu_quat");
  imu_gyro_adr_ = sensor("imu_gyro");
  imu_accel_adr_ = sensor("imu_accel");
  // A perfect IMU reads the truth; a datasheet IMU is its own model; the
  // white-noise one is the scenario's noise.imu_* on the truth.
  auto& n = options_.noise;
  if (plant.imu.kind != ImuKind::WhiteNoise) n.imu_orientation = n.imu_gyro = n.imu_accel = n.imu_gyro_bias = n.imu_accel_bias = 0.0;
  gyro_bias_ = n.imu_gyro_bias * Eigen::Vector3d(gauss_(), gauss_(), gauss_());
  accel_bias_ = n.imu_accel_bias * Eigen::Vector3d(gauss_(), gauss_(), gauss_());
  if (plant.imu.kind == ImuKind::Datasheet) imu_.emplace(plant.imu, options.control_rate, gauss_);
}

Simulator::~Simulator() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

double Simulator::groundHeight(double x, double y) const {
  if (field_.rows == 0) {
    return terrain_.features.empty() ? 0.0 : featureHeight(terrain_.features, profile_, terrain_.width, x, y);
  }
  const double ground = std::max(field_.at(x, y), field_.base_z);
  if (terrain_.features.empty()) return ground;
  // Boxes stand on the profile's level under their centre, above the field.
  return std::max(ground, boxTop(terrain_.features, profile_, x, y));
}

void Simulator::reset(const plant::JointVector& q) {
  mj_resetData(model_, data_);
  for (int k = 0; k < plant::kNumJoints; ++k) data_->qpos[7 + k] = q[k];
  data_->qpos[2] = robot_.stance_height;
  mj_kinematics(model_, data_);
  // Lower or raise the body so that the lowest foot touches the ground.
  double gap = 1e9;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const mjtNum* p = data_->site_xpos + 3 * tip_site_[static_cast<std::size_t>(i)];
    gap = std::min(gap, p[2] - robot_.foot_radius - groundHeight(p[0], p[1]));
  }
  data_->qpos[2] -= gap - 1e-4;
  mj_forward(model_, data_);
  for (int k = 0; k < plant::kNumJoints; ++k) sea_[static_cast<std::size_t>(k)].reset(data_->qpos[7 + k]);
  applied_.setZero();
  reading_.setZero();
  for (FaultState& f : faults_) f.begun = false;
  sensing_delay_.reset();
  actuation_delay_.reset();
  actuation_delay_.push(plant::JointVector::Zero());  // the drives held no command before the first
  for (auto& e : encoders_) e.reset();
  ticks_since_imu_ = ticks_per_imu_;  // an IMU sample at once
  heading_drift_ = 0.0;
  slam_.reset();
  scanner_.reset();
  scan_fresh_ = false;
  if (imu_) {
    // Powered up at rest: aligned to gravity (MuJoCo's accelerometer right
    // after a reset reads the feet's first contact, not the rest).
    const mjtNum* w = data_->sensordata + imu_quat_adr_;
    const Eigen::Quaterniond truth(w[0], w[1], w[2], w[3]);
    imu_->reset(data_->time, truth, truth.conjugate() * Eigen::Vector3d(0.0, 0.0, model::kGravity));
    sensed_.imu = imu_->output();
  }
  step_wall_ = 0.0;
}

plant::PlantState Simulator::measure() {
  const auto& n = options_.noise;
  // A draw only where there is noise: a noiseless run costs nothing here.
  auto noise = [&](double sigma) { return sigma > 0.0 ? sigma * gauss_() : 0.0; };
  plant::PlantState m = sensed_;  // the IMU sample is held between updates
  m.time = data_->time;
  for (int k = 0; k < plant::kNumJoints; ++k) {
    auto& encoder = encoders_[static_cast<std::size_t>(k)];
    m.q[k] = encoder.quantize(data_->qpos[7 + k] + noise(n.joint_position));
    // As a drive reports it (differences of readings, filtered), or the truth plus noise.
    m.qd[k] = options_.plant.velocity_filter > 0.0 ? encoder.update(m.q[k]) : data_->qvel[6 + k] + noise(n.joint_velocity);
    // The drive's spring-deflection torque (the applied torque for a first-order SEA).
    m.tau[k] = reading_[k] + noise(n.joint_torque);
  }
  bool imu_lost = false;
  for (FaultState& f : faults_) {
    if (!f.fault.activeAt(data_->time)) continue;
    const int k = f.fault.jointIndex();  // meaningless for imu_dropout, which uses no joint
    switch (f.fault.type) {
      case FaultType::EncoderFrozen: {
        if (!f.begun) f.held = m.q[k];
        f.begun = true;
        m.q[k] = f.held;
        auto& encoder = encoders_[static_cast<std::size_t>(k)];
        m.qd[k] = options_.plant.velocity_filter > 0.0 ? encoder.update(f.held) : 0.0;
        break;
      }
      case FaultType::EncoderNoise: {
        auto& encoder = encoders_[static_cast<std::size_t>(k)];
        m.q[k] = encoder.quantize(m.q[k] + f.fault.noise * gauss_());
        if (options_.plant.velocity_filter > 0.0) m.qd[k] = encoder.update(m.q[k]);
        break;
      }
      case FaultType::TorqueBias: m.tau[k] += f.fault.bias; break;
      case FaultType::ImuDropout: imu_lost = true; break;
      default: break;  // the actuator faults act in step()
    }
  }
  {
    const mjtNum* w = data_->qpos + 3;
    slam_.tick(data_->time, Eigen::Vector3d(data_->qpos[0], data_->qpos[1], data_->qpos[2]),
               model::headingOf(Eigen::Quaterniond(w[0], w[1], w[2], w[3])));
    scan_fresh_ = scanner_.tick(model_, data_, data_->time, Eigen::Vector3d(data_->qpos[0], data_->qpos[1], data_->qpos[2]),
                                Eigen::Quaterniond(w[0], w[1], w[2], w[3]));
  }
  if (imu_) {
    // The unit runs on through a dropout; what it delivers meanwhile is lost.
    const mjtNum* g = data_->sensordata + imu_gyro_adr_;
    const mjtNum* a = data_->sensordata + imu_accel_adr_;
    const bool fresh = imu_->tick(data_->time, Eigen::Vector3d(g[0], g[1], g[2]), Eigen::Vector3d(a[0], a[1], a[2]));
    if (fresh && !imu_lost) m.imu = imu_->output();
  } else if (imu_lost) {
    ticks_since_imu_ = std::min(ticks_since_imu_ + 1, ticks_per_imu_);  // the next sample comes as it returns
  } else if (++ticks_since_imu_ >= ticks_per_imu_) {
    ticks_since_imu_ = 0;
    const mjtNum* q = data_->sensordata + imu_quat_adr_;
    const Eigen::Vector3d tilt(noise(n.imu_orientation), noise(n.imu_orientation), noise(n.imu_orientation));
    const Eigen::Quaterniond truth(q[0], q[1], q[2], q[3]);
    // An AHRS holds roll and pitch to gravity, but with no magnetometer
    // (none is assumed: steel, motors, mines) its heading is the gyro's
    // integral, so it drifts at the gyro bias's vertical component.
    heading_drift_ += (truth * gyro_bias_).z() * ticks_per_imu_ / options_.control_rate;
    m.imu.orientation = (Eigen::Quaterniond(Eigen::AngleAxisd(heading_drift_, Eigen::Vector3d::UnitZ())) * truth *
                         Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.norm() > 0 ? tilt.normalized() : Eigen::Vector3d::UnitZ()))).normalized();
    const mjtNum* g = data_->sensordata + imu_gyro_adr_;
    const mjtNum* a = data_->sensordata + imu_accel_adr_;
    m.imu.angular_velocity = Eigen::Vector3d(g[0], g[1], g[2]) + gyro_bias_ +
                             Eigen::Vector3d(noise(n.imu_gyro), noise(n.imu_gyro), noise(n.imu_gyro));
    m.imu.linear_acceleration = Eigen::Vector3d(a[0], a[1], a[2]) + accel_bias_ +
                                Eigen::Vector3d(noise(n.imu_accel), noise(n.imu_accel), noise(n.imu_accel));
    m.imu.stamp = data_->time;
  }
  return m;
}

const plant::PlantState& Simulator::sense() {
  sensed_ = measure();
  return sensing_delay_.push(sensed_);
}

void Simulator::setFaults(const Faults& faults) {
  faults_.clear();
  for (const Fault& f : faults) faults_.push_back(FaultState{f, false, 0.0});
}

// The torque on joint k this substep under an actuator fault (limp, locked,
// broken linkage, weak); sets what its drive reports in reading_.
double Simulator::faultedTorque(const FaultState& f, int k, double command, double dt) {
  SeaActuator& sea = sea_[static_cast<std::size_t>(k)];
  const double q = data_->qpos[7 + k], qd = data_->qvel[6 + k];
  const double arm = sea.momentArm(q);
  const TwoMassSeaParams& tm = options_.plant.two_mass;
  switch (f.fault.type) {
    case FaultType::Limp: {
      // No motor force; the screw, back-driven, drags with its viscous friction.
      sea.step(0.0, q, qd, dt);
      reading_[k] = 0.0;
      return -tm.viscous_friction * arm * arm * qd;
    }
    case FaultType::BrokenLinkage:
      sea.step(command, q, qd, dt);  // the drive runs on, against nothing
      reading_[k] = 0.0;
      return 0.0;
    case FaultType::Locked: {
      // The jammed screw holds the motor end; the spring holds the joint.
      // A first-order plant has no spring: a lock that yields 0.01 rad at
      // the rated peak torque stands in for it.
      const double stiffness = options_.plant.actuator == ActuatorModel::TwoMass
                                   ? tm.spring_stiffness * draw_.spring_scale[static_cast<std::size_t>(k)] * arm * arm
                                   : sea.peakTorque(f.held) / 0.01;
      const double damping = tm.spring_damping * arm * arm;
      const double tau = -stiffness * (q - f.held) - damping * qd;
      reading_[k] = tau;
      return tau;
    }
    case FaultType::Weak: {
      const double cap = f.fault.fraction * sea.peakTorque(q);
      const double tau = sea.step(std::clamp(command, -cap, cap), q, qd, dt);
      reading_[k] = tau;
      return tau;
    }
    default: break;
  }
  return sea.step(command, q, qd, dt);
}

void Simulator::step(const plant::JointCommand& command) {
  const plant::JointVector& tau = actuation_delay_.push(command.tau);
  const double dt = model_->opt.timestep;
  for (int s = 0; s < substeps_; ++s) {
    std::array<bool, plant::kNumJoints> faulted{};
    for (FaultState& f : faults_) {
      if (!onActuator(f.fault.type) || !f.fault.activeAt(data_->time)) continue;
      const int k = f.fault.jointIndex();
      if (faulted[static_cast<std::size_t>(k)]) continue;  // the first listed acts on a joint
      faulted[static_cast<std::size_t>(k)] = true;
      if (f.fault.type == FaultType::Locked && !f.begun) f.held = data_->qpos[7 + k];
      f.begun = true;
      applied_[k] = faultedTorque(f, k, tau[k], dt);
    }
    for (int k = 0; k < plant::kNumJoints; ++k) {
      if (faulted[static_cast<std::size_t>(k)]) continue;
      applied_[k] = sea_[static_cast<std::size_t>(k)].step(tau[k], data_->qpos[7 + k], data_->qvel[6 + k], dt);
      reading_[k] = applied_[k];
    }
    for (int k = 0; k < plant::kNumJoints; ++k) data_->qfrc_applied[6 + k] = applied_[k];
    const auto t0 = std::chrono::steady_clock::now();
    mj_step(model_, data_);
    step_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

void Simulator::setBodyForce(const Eigen::Vector3d& force) {
  for (int a = 0; a < 3; ++a) data_->xfrc_applied[6 * body_id_ + a] = force[a];
}

GroundTruth Simulator::truth() const {
  GroundTruth g;
  const mjtNum* q = data_->qpos;
  g.position = Eigen::Vector3d(q[0], q[1], q[2]);
  g.orientation = Eigen::Quaterniond(q[3], q[4], q[5], q[6]);
  g.linear_velocity = Eigen::Vector3d(data_->qvel[0], data_->qvel[1], data_->qvel[2]);
  g.angular_velocity = Eigen::Vector3d(data_->qvel[3], data_->qvel[4], data_->qvel[5]);  // free joint: body frame
  const mjtNum* com = data_->subtree_com + 3 * body_id_;  // the body and every link below it
  g.com = Eigen::Vector3d(com[0], com[1], com[2]);
  const Eigen::Matrix3d r = g.orientation.toRotationMatrix();
  for (int i = 0; i < model::kNumLegs; ++i) {
    const mjtNum* p = data_->site_xpos + 3 * tip_site_[static_cast<std::size_t>(i)];
    g.tip[static_cast<std::size_t>(i)] = r.transpose() * (Eigen::Vector3d(p[0], p[1], p[2]) - g.position);
  }
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const bool wall1 = wall_geom_[static_cast<std::size_t>(con.geom1)] != 0;
    const bool wall2 = wall_geom_[static_cast<std::size_t>(con.geom2)] != 0;
    if ((wall1 && model_->geom_bodyid[con.geom2] != 0) || (wall2 && model_->geom_bodyid[con.geom1] != 0))
      g.wall_contact = true;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const int foot = foot_geom_[static_cast<std::size_t>(i)];
      if (con.geom1 != foot && con.geom2 != foot) continue;
      const int other = con.geom1 == foot ? con.geom2 : con.geom1;
      if (model_->geom_bodyid[other] != 0) continue;  // only the ground (world body) counts
      mjtNum force[6];
      mj_contactForce(model_, data_, c, force);
      g.contact[static_cast<std::size_t>(i)] = true;
      g.normal_force[static_cast<std::size_t>(i)] += force[0];
      // con.frame's first row is the contact normal (world).
      constexpr double kFaceForce = 5.0;  // N: a touch, not a graze (the contact score's truth force)
      const double cos45 = std::sqrt(0.5);
      if (force[0] > kFaceForce && std::abs(con.frame[2]) < cos45) g.face_contact[static_cast<std::size_t>(i)] = true;
    }
  }
  return g;
}

}  // namespace leggo::sim
