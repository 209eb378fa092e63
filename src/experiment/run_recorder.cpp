#include "leggo/experiment/run_recorder.hpp"

#include "leggo/model/heading.hpp"

#include <cmath>
#include <sstream>

#include "leggo/config/config_error.hpp"

namespace leggo::experiment {

const RunRow& RunRecorder::record(const trajectory::Twist& command, const plant::PlantState& sensed,
                                  const plant::JointCommand& joint_command, const control::Controller& controller,
                                  const sim::Simulator& sim, const sim::GroundTruth& truth) {
  RunRow& row = row_;
  const locomotion::LocomotionOutput& out = controller.locomotionOutput();
  row.t = sim.time();
  row.command = command;
  row.twist = out.applied;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto u = static_cast<std::size_t>(i);
    row.signal[u] = static_cast<int>(out.legs[u].signal);
    row.tip_cmd[u] = out.legs[u].tip.position;
    row.tip[u] = truth.tip[u];
    row.contact[u] = truth.contact[u];
    row.normal_force[u] = truth.normal_force[u];
    row.contact_est[u] = controller.contacts()[u].contact;
    row.normal_est[u] = controller.contacts()[u].normal;
    row.stumble[u] = out.legs[u].stumbled;
    row.face_contact[u] = truth.face_contact[u];
  }
  row.step_found = out.step_found;
  row.wall_contact = truth.wall_contact;
  row.tau_cmd = joint_command.tau;
  row.tau = sim.appliedTorque();
  const mjData* d = sim.data();
  double power = 0.0;
  for (int j = 0; j < plant::kNumJoints; ++j) {
    const auto u = static_cast<std::size_t>(j);
    row.q[j] = d->qpos[7 + j];
    row.qd[j] = d->qvel[6 + j];
    const sim::SeaActuator& sea = sim.actuators()[u];
    thermal_[u] = sea.thermalLoad();
    sea_force_[u] = sea.springForce();
    sea_deflection_[u] = sea.deflection();
    power += sea.electricalPower();
  }
  row.electrical_power = power;
  row.body_position = truth.position;
  row.body_orientation = truth.orientation;
  row.body_velocity = truth.linear_velocity;
  row.body_rate = truth.angular_velocity;
  row.imu_orientation = sensed.imu.orientation;
  row.imu_gyro = sensed.imu.angular_velocity;
  row.imu_accel = sensed.imu.linear_acceleration;
  const control::BodyEstimate& estimate = controller.estimate();
  row.est_position = estimate.position;
  row.est_velocity = estimate.velocity;
  row.est_orientation = estimate.orientation;
  const control::BodyEstimate& in_map = controller.mapEstimate();
  row.map_pose = {in_map.position.x(), in_map.position.y(), model::headingOf(in_map.orientation)};
  row.stance_status = static_cast<int>(controller.tipController().stanceForces().status);
  row.limiter = static_cast<int>(out.limit.limiter);
  row.limit_scale = out.limit.scale;
  row.step_frequency = out.frequency;
  const sim::SlamPose& slam = sim.slamPose();
  row.slam_valid = slam.valid;
  row.slam_position = slam.position;
  row.slam_yaw = slam.yaw;
  metrics_.add(row);
  metrics_.addThermal(thermal_);
  metrics_.addActuators(sea_force_, sea_deflection_);
  return row;
}

std::string limitNotice(const locomotion::CommandLimit& limit, double t) {
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << "t = " << t << " s: command (vx " << limit.requested.vx << " m/s, vy " << limit.requested.vy
      << " m/s, wz " << limit.requested.wz << " rad/s) ";
  if (!limit.clamped()) return msg.str() + "no longer limited";
  msg << "limited by " << locomotion::toString(limit.limiter) << " to (vx " << limit.limited.vx << ", vy "
      << limit.limited.vy << ", wz " << limit.limited.wz << "), scale " << limit.scale << " at "
      << limit.frequency << " Hz";
  return msg.str();
}

std::string frequencyNotice(double asked, double target, double t) {
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << "t = " << t << " s: step frequency ";
  if (target > asked) {
    msg << "raised from " << asked << " Hz to " << target << " Hz for the command";
  } else {
    msg << "back to " << asked << " Hz";
  }
  return msg.str();
}

std::string walkableText(const std::string& gait, const locomotion::LocomotionModel::TopSpeed& top) {
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << gait << " walks at most " << top.speed << " m/s straight ahead at " << top.frequency
      << " Hz within the joints' speed envelope and the workspace";
  return msg.str();
}

std::string commandBeyondLimitsNotice(const Scenario& scenario, const locomotion::LocomotionModel& model) {
  const int gait = model.gaitIndex(scenario.gait);
  if (gait < 0) return "";
  double fastest = 0.0, at = 0.0;
  for (const auto& p : scenario.command) {
    const double v = std::hypot(p.twist.vx, p.twist.vy);
    if (v > fastest) {
      fastest = v;
      at = p.t;
    }
  }
  const locomotion::LocomotionModel::TopSpeed top = model.walkableTopSpeed(gait, scenario.step_frequency);
  if (!(fastest > 1.001 * top.speed)) return "";
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << "the command at t = " << at << " s asks for " << fastest << " m/s; "
      << walkableText(scenario.gait, top) << ", so the limiter will cut it";
  return msg.str();
}

void checkCommandWalkable(const Scenario& scenario, const locomotion::LocomotionModel& model) {
  const int gait = model.gaitIndex(scenario.gait);
  if (gait < 0 || model.params().adapt_frequency) return;  // the closed loop picks a frequency it can walk at
  bool moves = !scenario.path.empty();
  for (const auto& p : scenario.command) moves = moves || p.twist.vx != 0.0 || p.twist.vy != 0.0 || p.twist.wz != 0.0;
  const double f = scenario.step_frequency;
  if (!moves || model.straightSpeedLimit(gait, f) > 0.0) return;
  // The highest frequency, below the one asked, at which the gait walks.
  const double lo = model.params().min_frequency;
  double best = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double g = lo + (f - lo) * k / 200.0;
    if (model.straightSpeedLimit(gait, g) > 0.0) best = g;
  }
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << scenario.gait << " cannot walk at " << f
      << " Hz: its swing's lift alone asks the joints for more than their speed envelope, so the command limiter "
      << "would cut every command to zero; ";
  if (best > 0.0) {
    msg << "it walks up to " << best << " Hz";
  } else {
    msg << "it walks at no frequency of this controller";
  }
  msg << " (or run the closed loop, which picks its own frequency)";
  throw config::ConfigError(scenario.source, 0, "step_frequency", msg.str());
}

}  // namespace leggo::experiment
