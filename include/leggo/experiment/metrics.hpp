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
//   body_height_p2p_detrended_m  likewise, of z about the chord from the cycle's first
//                              sample to its last: without the climb of a slope (truth, like the above)
//   tip_tracking_rms_m         RMS over legs and ticks of |commanded − actual tip|
//   joint_torque_peak_nm / _rms_nm   per joint type, applied torque over all legs
//   thermal_load_peak          per joint type, largest SEA thermal state (1 = continuous rating)
// distance_m and mean_speed_mps are straight-line (start to end): for a turn
// or a back-and-forth profile, path_length_m and the ratio below say more.
//   heading_change_deg         body yaw at the end − at the start of walking (unwrapped)
//   yaw_rate_rms_error_radps   RMS of world yaw rate − commanded yaw rate while walking
//   path_length_m              length of the body's xy path while walking
//   cross_track_rms_m / _max_m distance of the body from the path the commanded twist
//                              traces from the pose walking started in (sampled at 10 Hz)
//   walked_commanded_ratio     path length over the commanded twist's path length
//   progress_m                 how far along the commanded path the body is at the end
//                              (path_progress.hpp: the arc length of its nearest point)
//   commanded_path_m           the commanded path's length
//   progress_ratio             progress_m over commanded_path_m (jitter and detours add nothing)
//   limited_speed_mps          mean speed of the command after the limiter, while walking
//   limited_share              share of walking time the command was limited, and by what
//   body_roll_rms_deg / body_pitch_rms_deg   while walking
//   cost_of_transport          mechanical: ∫ Σ|τ·q̇| dt / (m g path length)
//   electrical_power_mean_w    the drives' electrical power (log column electrical_power) while walking
//   electrical_cost_of_transport  ∫ electrical power dt / (m g path length)
//   sea_force_peak_n / sea_deflection_peak_m  per joint type, along the actuator
//   stumbles / stumbles_per_leg  blocked swings the closed loop's stumble reflex found
//   stumble_detection          the reflex scored against MuJoCo's face contacts (stumble_score.hpp)
//   step_found_peak_m          the highest step between the feet's grounds its swings rose for
//   wall_contact_s / wall_touches  MuJoCo: time any part of the robot touched a tunnel's wall, and
//                              how many separate touches
//   joint_speed                per joint type while walking: |q̇| and |q̇| over the envelope
//                              (joint_speed_score.hpp), p99 and peak, share above it

#include <array>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "leggo/experiment/contact_score.hpp"
#include "leggo/experiment/estimation_score.hpp"
#include "leggo/experiment/joint_speed_score.hpp"
#include "leggo/experiment/path_progress.hpp"
#include "leggo/experiment/run_log.hpp"
#include "leggo/experiment/path_score.hpp"
#include "leggo/experiment/stumble_score.hpp"

namespace leggo::experiment {

struct Metrics {
  double distance_m = 0, commanded_speed_mps = 0, limited_speed_mps = 0, mean_speed_mps = 0, lateral_velocity_rms_mps = 0;
  double body_height_p2p_m = 0, body_height_p2p_detrended_m = 0, tip_tracking_rms_m = 0;
  /// As the paper measured it: from the SLAM payload's poses (NaN without a payload).
  double body_height_p2p_slam_m = 0;
  std::array<double, 3> joint_torque_peak_nm{}, joint_torque_rms_nm{}, thermal_load_peak{};
  bool fell = false;
  double sim_time_s = 0, wall_time_s = 0, real_time_factor = 0, outside_step_share = 0;
  bool complete = false;
  int gait_cycles = 0;
  double heading_change_deg = 0, yaw_rate_rms_error_radps = 0, path_length_m = 0;
  double cross_track_rms_m = 0, cross_track_max_m = 0, walked_commanded_ratio = 0, limited_share = 0;
  double progress_m = 0, commanded_path_m = 0, progress_ratio = 0;
  std::map<std::string, double> limited_by;  ///< limiter name → share of walking time
  double body_roll_rms_deg = 0, body_pitch_rms_deg = 0, cost_of_transport = 0;
  std::array<double, 3> sea_force_peak_n{}, sea_deflection_peak_m{};
  ContactScore contact;  ///< the contact detector against MuJoCo's contacts
  EstimationScore estimation;  ///< the state estimator against MuJoCo's body state
  JointSpeedStats joint_speed;  ///< while walking, against the envelope (zero without one)
  std::array<int, model::kNumLegs> stumbles{};  ///< per leg, blocked swings the stumble reflex found
  double step_found_peak_m = 0;  ///< the highest step the swings rose for
  double wall_contact_s = 0;     ///< s any part of the robot touched a tunnel's wall
  int wall_touches = 0;          ///< separate touches (each from the first tick of contact)
  StumbleScore stumble;          ///< the stumble reflex against MuJoCo's face contacts
  double electrical_power_mean_w = 0, electrical_cost_of_transport = 0;
  PathScore path;                ///< against the scenario's path (when it gives one)
};

nlohmann::json toJson(const Metrics& m);

/// One key of a run's metrics.json: what `leggo describe metrics` prints.
struct MetricDoc {
  const char* key;      ///< dotted; `[]` for the items of a list
  const char* unit;     ///< "" for none
  const char* meaning;  ///< "(when …)" for a key only some runs have
};
/// Every key a run's metrics.json holds: toJson's, and what the scenario
/// runner and the fault report add (a test compares them with a real run's).
const std::vector<MetricDoc>& metricDocs();

class MetricsAccumulator {
 public:
  /// `mass`: the robot's, kg, for the cost of transport.
  /// `stall_after`: the scenario's (path_progress.hpp); a log read back needs none.
  MetricsAccumulator(double step_frequency, double mass,
                     double stall_after = std::numeric_limits<double>::infinity())
      : frequency_(step_frequency), mass_(mass), progress_(stall_after) {}
  void add(const RunRow& row);
  /// Record the actuators' thermal state (per joint) as it evolves.
  void addThermal(const std::array<double, 18>& thermal);
  /// Record the actuators' force and spring deflection (per joint).
  void addActuators(const std::array<double, 18>& force, const std::array<double, 18>& deflection);
  /// Score the joints' speeds against `envelope` (without it, joint_speed stays zero).
  void setJointSpeedEnvelope(const model::JointSpeedEnvelope& envelope) { joint_speed_ = JointSpeedScorer(envelope); }
  /// Score the body against the scenario's path (without it, no path_following).
  void setPath(const ScenarioPath& path);
  Metrics finish() const;  ///< the run-level fields (wall time, fell, ...) are the caller's
  /// Progress along the commanded path so far (the runner ends a run on it).
  const PathProgress& progress() const { return progress_; }

 private:
  void addPath(const RunRow& r, const Eigen::Vector2d& xy, double yaw_raw);
  void addEffort(const RunRow& r, double dt, double cmd_speed);
  void addCycle(const RunRow& r);
  double frequency_;
  double mass_;
  bool started_ = false, walking_ = false;
  // Heading, path and the commanded twist's reference path.
  double prev_t_ = 0.0;
  Eigen::Vector2d walk_xy_ = Eigen::Vector2d::Zero();
  double yaw_start_ = 0.0, yaw_ = 0.0, last_yaw_raw_ = 0.0, sum_yaw_rate_err2_ = 0.0;
  double path_ = 0.0, next_sample_ = 0.0;
  std::vector<Eigen::Vector2d> ref_samples_, body_samples_;
  PathProgress progress_;  // the commanded path, progress along it, and the stall
  std::array<int, model::kNumLegs> stumbles_{};
  StumbleScorer stumble_;
  PathScorer path_score_;
  double electrical_energy_ = 0.0;  // J while walking
  double step_found_peak_ = 0.0;
  double wall_contact_ = 0.0;
  int wall_touches_ = 0;
  bool wall_before_ = false;
  std::array<long, 4> limiter_ticks_{};  // walking ticks per locomotion::Limiter (0: not limited)
  double sum_roll2_ = 0.0, sum_pitch2_ = 0.0, work_ = 0.0;
  std::array<double, 3> force_peak_{}, deflection_peak_{};
  Eigen::Vector2d start_xy_ = Eigen::Vector2d::Zero(), last_xy_ = Eigen::Vector2d::Zero();
  double walk_start_ = 0.0, last_t_ = 0.0;
  double sum_cmd_speed_ = 0, sum_limited_speed_ = 0, sum_lat2_ = 0, sum_tip2_ = 0;
  long walk_ticks_ = 0, tip_samples_ = 0;
  std::array<double, 3> peak_{}, sum_tau2_{}, thermal_{};
  long tau_samples_ = 0;
  // Body height per gait cycle while walking.
  double cycle_start_ = 0.0, cycle_min_ = 1e9, cycle_max_ = -1e9;
  std::vector<double> cycle_p2p_, cycle_detrended_p2p_, cycle_slam_p2p_;
  double slam_min_ = 1e9, slam_max_ = -1e9;
  bool slam_whole_ = true;  // every row of the cycle under way had a SLAM pose
  std::vector<std::pair<double, double>> cycle_samples_;  // (t, body z) of the cycle under way
  ContactScorer contact_;
  EstimationScorer estimation_;
  JointSpeedScorer joint_speed_;
};

}  // namespace leggo::experiment
