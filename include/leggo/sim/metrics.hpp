#pragma once
// The metrics of a run (metrics.json), computed from its log rows — so the
// same arithmetic serves a live run and a log read back from disk.
//
// "Walking" is from the first tick with a non-zero command to the end.
//   distance_m                 |body xy at the end − at the start|
//   commanded_speed_mps        mean commanded linear speed while walking
//   mean_speed_mps             distance / walking time
//   lateral_velocity_rms_mps   RMS of the body-frame lateral velocity while walking
//   body_height_p2p_m          median over whole gait cycles (1/f each) of max − min body z
//   tip_tracking_rms_m         RMS over legs and ticks of |commanded − actual tip|
//   joint_torque_peak_nm / _rms_nm   per joint type, applied torque over all legs
//   thermal_load_peak          per joint type, largest SEA thermal state (1 = continuous rating)

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "leggo/sim/run_log.hpp"

namespace leggo::sim {

struct Metrics {
  double distance_m = 0, commanded_speed_mps = 0, mean_speed_mps = 0, lateral_velocity_rms_mps = 0;
  double body_height_p2p_m = 0, tip_tracking_rms_m = 0;
  std::array<double, 3> joint_torque_peak_nm{}, joint_torque_rms_nm{}, thermal_load_peak{};
  bool fell = false;
  double sim_time_s = 0, wall_time_s = 0, real_time_factor = 0, outside_step_share = 0;
  bool complete = false;
  int gait_cycles = 0;
};

nlohmann::json toJson(const Metrics& m);

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double step_frequency) : frequency_(step_frequency) {}
  void add(const RunRow& row);
  /// Record the actuators' thermal state (per joint) as it evolves.
  void addThermal(const std::array<double, 18>& thermal);
  Metrics finish() const;  ///< the run-level fields (wall time, fell, ...) are the caller's

 private:
  double frequency_;
  bool started_ = false, walking_ = false;
  Eigen::Vector2d start_xy_ = Eigen::Vector2d::Zero(), last_xy_ = Eigen::Vector2d::Zero();
  double walk_start_ = 0.0, last_t_ = 0.0;
  double sum_cmd_speed_ = 0, sum_lat2_ = 0, sum_tip2_ = 0;
  long walk_ticks_ = 0, tip_samples_ = 0;
  std::array<double, 3> peak_{}, sum_tau2_{}, thermal_{};
  long tau_samples_ = 0;
  // Body height per gait cycle while walking.
  double cycle_start_ = 0.0, cycle_min_ = 1e9, cycle_max_ = -1e9;
  std::vector<double> cycle_p2p_;
};

}  // namespace leggo::sim
