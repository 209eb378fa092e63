#include "leggo/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::sim {

nlohmann::json toJson(const Metrics& m) {
  auto perJoint = [](const std::array<double, 3>& v) {
    return nlohmann::json{{"coxa", v[0]}, {"femur", v[1]}, {"tibia", v[2]}};
  };
  return {{"distance_m", m.distance_m},
          {"commanded_speed_mps", m.commanded_speed_mps},
          {"mean_speed_mps", m.mean_speed_mps},
          {"lateral_velocity_rms_mps", m.lateral_velocity_rms_mps},
          {"body_height_p2p_m", m.body_height_p2p_m},
          {"tip_tracking_rms_m", m.tip_tracking_rms_m},
          {"joint_torque_peak_nm", perJoint(m.joint_torque_peak_nm)},
          {"joint_torque_rms_nm", perJoint(m.joint_torque_rms_nm)},
          {"thermal_load_peak", perJoint(m.thermal_load_peak)},
          {"gait_cycles", m.gait_cycles},
          {"fell", m.fell},
          {"sim_time_s", m.sim_time_s},
          {"wall_time_s", m.wall_time_s},
          {"real_time_factor", m.real_time_factor},
          {"outside_step_share", m.outside_step_share},
          {"complete", m.complete}};
}

void MetricsAccumulator::add(const RunRow& r) {
  const Eigen::Vector2d xy = r.body_position.head<2>();
  if (!started_) {
    start_xy_ = xy;
    started_ = true;
  }
  last_xy_ = xy;
  last_t_ = r.t;
  const double cmd_speed = std::hypot(r.command.vx, r.command.vy);
  if (!walking_ && (cmd_speed > 0.0 || r.command.wz != 0.0)) {
    walking_ = true;
    walk_start_ = r.t;
    cycle_start_ = r.t;
  }
  if (!walking_) return;

  ++walk_ticks_;
  sum_cmd_speed_ += cmd_speed;
  const Eigen::Vector3d v_body = r.body_orientation.inverse() * r.body_velocity;
  sum_lat2_ += v_body.y() * v_body.y();
  for (std::size_t i = 0; i < r.tip.size(); ++i) {
    sum_tip2_ += (r.tip_cmd[i] - r.tip[i]).squaredNorm();
    ++tip_samples_;
  }
  for (int j = 0; j < plant::kNumJoints; ++j) {
    const auto k = static_cast<std::size_t>(j % 3);
    peak_[k] = std::max(peak_[k], std::abs(r.tau[j]));
    sum_tau2_[k] += r.tau[j] * r.tau[j];
  }
  tau_samples_ += 6;
  // Gait cycles of 1/f from the start of walking.
  if (r.t - cycle_start_ >= 1.0 / frequency_) {
    cycle_p2p_.push_back(cycle_max_ - cycle_min_);
    cycle_start_ += 1.0 / frequency_;
    cycle_min_ = 1e9;
    cycle_max_ = -1e9;
  }
  cycle_min_ = std::min(cycle_min_, r.body_position.z());
  cycle_max_ = std::max(cycle_max_, r.body_position.z());
}

void MetricsAccumulator::addThermal(const std::array<double, 18>& thermal) {
  for (std::size_t j = 0; j < thermal.size(); ++j) thermal_[j % 3] = std::max(thermal_[j % 3], thermal[j]);
}

Metrics MetricsAccumulator::finish() const {
  Metrics m;
  m.distance_m = (last_xy_ - start_xy_).norm();
  if (walk_ticks_ > 0) {
    const double n = static_cast<double>(walk_ticks_);
    m.commanded_speed_mps = sum_cmd_speed_ / n;
    const double walk_time = last_t_ - walk_start_;
    m.mean_speed_mps = walk_time > 0 ? m.distance_m / walk_time : 0.0;
    m.lateral_velocity_rms_mps = std::sqrt(sum_lat2_ / n);
    m.tip_tracking_rms_m = std::sqrt(sum_tip2_ / static_cast<double>(tip_samples_));
    for (std::size_t k = 0; k < 3; ++k) {
      m.joint_torque_peak_nm[k] = peak_[k];
      m.joint_torque_rms_nm[k] = std::sqrt(sum_tau2_[k] / static_cast<double>(tau_samples_));
    }
  }
  m.thermal_load_peak = thermal_;
  // The first cycle holds the start (the twist ramp): leave it out when there are others.
  std::vector<double> cycles(cycle_p2p_.size() > 1 ? cycle_p2p_.begin() + 1 : cycle_p2p_.begin(), cycle_p2p_.end());
  m.gait_cycles = static_cast<int>(cycles.size());
  if (!cycles.empty()) {
    std::sort(cycles.begin(), cycles.end());
    const std::size_t mid = cycles.size() / 2;
    m.body_height_p2p_m = cycles.size() % 2 ? cycles[mid] : 0.5 * (cycles[mid - 1] + cycles[mid]);
  }
  return m;
}

}  // namespace leggo::sim
