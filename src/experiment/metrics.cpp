#include "leggo/experiment/metrics.hpp"

#include "leggo/model/heading.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace leggo::experiment {

namespace {

/// The stumble reflex's counts, and how it scored against MuJoCo.
void addStumbles(const Metrics& m, nlohmann::json& j) {
  nlohmann::json per_leg = nlohmann::json::object();
  for (std::size_t i = 0; i < m.stumbles.size(); ++i) per_leg[std::string(model::kLegNames[i])] = m.stumbles[i];
  j["stumbles"] = std::accumulate(m.stumbles.begin(), m.stumbles.end(), 0);
  j["stumbles_per_leg"] = per_leg;
  j["step_found_peak_m"] = m.step_found_peak_m;
  j["wall_contact_s"] = m.wall_contact_s;
  j["wall_touches"] = m.wall_touches;
  j["electrical_power_mean_w"] = m.electrical_power_mean_w;
  j["electrical_cost_of_transport"] = m.electrical_cost_of_transport;
  j["stumble_detection"] = {{"swings", m.stumble.swings},
                            {"blocked", m.stumble.blocked},
                            {"found", m.stumble.found},
                            {"grazes", m.stumble.grazes},
                            {"grazes_fired", m.stumble.grazes_fired},
                            {"false_alarms", m.stumble.false_alarms},
                            {"faces_on_descent", m.stumble.faces_on_descent}};
}

/// How the body walked the scenario's path, when it gives one.
void addPathFollowing(const PathScore& p, nlohmann::json& j) {
  if (!p.scored) return;
  j["path_following"] = {{"path_length_m", p.length_m},
                         {"cross_track_rms_m", p.cross_track_rms_m},
                         {"cross_track_max_m", p.cross_track_max_m},
                         {"goal_error_m", p.goal_error_m},
                         {"goal_reached", p.goal_reached},
                         {"time_to_goal_s", p.time_to_goal_s},
                         {"time_ratio", p.time_ratio}};
}

}  // namespace

nlohmann::json toJson(const Metrics& m) {
  auto perJoint = [](const std::array<double, 3>& v) {
    return nlohmann::json{{"coxa", v[0]}, {"femur", v[1]}, {"tibia", v[2]}};
  };
  nlohmann::json j = {{"distance_m", m.distance_m},
          {"commanded_speed_mps", m.commanded_speed_mps},
          {"mean_speed_mps", m.mean_speed_mps},
          {"lateral_velocity_rms_mps", m.lateral_velocity_rms_mps},
          {"body_height_p2p_m", m.body_height_p2p_m},
          {"body_height_p2p_detrended_m", m.body_height_p2p_detrended_m},
          {"body_height_p2p_slam_m", m.body_height_p2p_slam_m},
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
          {"complete", m.complete},
          {"heading_change_deg", m.heading_change_deg},
          {"yaw_rate_rms_error_radps", m.yaw_rate_rms_error_radps},
          {"path_length_m", m.path_length_m},
          {"cross_track_rms_m", m.cross_track_rms_m},
          {"cross_track_max_m", m.cross_track_max_m},
          {"progress_m", m.progress_m},
          {"commanded_path_m", m.commanded_path_m},
          {"progress_ratio", m.progress_ratio},
          {"walked_commanded_ratio", m.walked_commanded_ratio},
          {"limited_speed_mps", m.limited_speed_mps},
          {"limited_share", m.limited_share},
          {"limited_by", m.limited_by},
          {"body_roll_rms_deg", m.body_roll_rms_deg},
          {"body_pitch_rms_deg", m.body_pitch_rms_deg},
          {"cost_of_transport", m.cost_of_transport},
          {"sea_force_peak_n", perJoint(m.sea_force_peak_n)},
          {"sea_deflection_peak_m", perJoint(m.sea_deflection_peak_m)},
          {"joint_speed",
           {{"p99_radps", perJoint(m.joint_speed.p99_radps)},
            {"peak_radps", perJoint(m.joint_speed.peak_radps)},
            {"envelope_p99", perJoint(m.joint_speed.envelope_p99)},
            {"envelope_peak", perJoint(m.joint_speed.envelope_peak)},
            {"above_envelope_share", perJoint(m.joint_speed.above_envelope_share)}}},
          {"contact_detection",
           {{"precision", m.contact.precision},
            {"recall", m.contact.recall},
            {"f1", m.contact.f1},
            {"touchdowns", m.contact.touchdowns},
            {"missed_touchdowns", m.contact.missed_touchdowns},
            {"liftoffs", m.contact.liftoffs},
            {"missed_liftoffs", m.contact.missed_liftoffs},
            {"impacts", m.contact.impacts},
            {"touchdown_delay_ms", {{"median", m.contact.touchdown_delay_median_ms}, {"p95", m.contact.touchdown_delay_p95_ms}}},
            {"liftoff_delay_ms", {{"median", m.contact.liftoff_delay_median_ms}, {"p95", m.contact.liftoff_delay_p95_ms}}}}},
          {"state_estimation",
           {{"distance_m", m.estimation.distance},
            {"translation_drift_percent", m.estimation.translation_drift_percent},
            {"vertical_drift_m", m.estimation.vertical_drift},
            {"yaw_drift_deg_per_m", m.estimation.yaw_drift_deg_per_m},
            {"velocity_rmse_mps", m.estimation.velocity_rmse},
            {"lateral_velocity_rmse_mps", m.estimation.lateral_velocity_rmse},
            {"imu_yaw_drift_deg_per_m", m.estimation.imu_yaw_drift_deg_per_m},
            {"imu_tilt_rms_deg", m.estimation.imu_tilt_rms_deg},
            {"heading_error_rms_deg", m.estimation.heading_error_rms_deg},
            {"heading_error_max_deg", m.estimation.heading_error_max_deg},
            {"heading_error_max_where_imu_within_1deg", m.estimation.heading_error_max_imu_within_1deg},
            {"imu_heading_error_max_deg", m.estimation.imu_heading_error_max_deg},
            {"gyro_floor_heading_error_max_deg", m.estimation.gyro_floor_heading_error_max_deg},
            {"gyro_floor_lateral_drift_max_m", m.estimation.gyro_floor_lateral_drift_max_m}}}};
  addStumbles(m, j);
  addPathFollowing(m.path, j);
  return j;
}

namespace {

// metricDocs()'s table: a key per line, in the order metrics.json has them.
const std::vector<MetricDoc> kMetricDocs = {
    {"scenario", "", "the scenario's name"},
    {"seed", "", "the seed the run drew its sensor noise with"},
    {"plant_seed", "", "the seed the run drew the plant's model error with (masses, springs, friction)"},
    {"terrain_seed", "", "the seed the run drew the terrain's rocks and undulation with"},
    {"seed_set", "", "development (seeds up to 999: tune on these), evaluation (1001 and up: measure on these), or "
                     "mixed when the run's three seeds are not of one set"},
    {"controller_mode", "", "paper or closed_loop"},
    {"state_estimator_filter", "", "linear_kf or invariant_ekf"},
    {"complete", "", "false when a signal stopped the run before its end"},
    {"fell", "", "the robot fell (the run ended there)"},
    {"fall", "", "how and when it fell (when it fell)"},
    {"stalled", "", "no progress along the commanded path for the scenario's stall_after while asked to move (the run ended there)"},
    {"stall", "", "when it stalled and how far it had come (when it stalled)"},
    {"localization.corrections.fused", "", "pose corrections (the plant's SLAM) fused into the map to odom transform (when localization is enabled)"},
    {"localization.corrections.not_finite", "", "refused: a value not finite (when localization is enabled)"},
    {"localization.corrections.not_positive_definite", "", "refused: a covariance not symmetric positive definite (when localization is enabled)"},
    {"localization.corrections.from_the_future", "", "refused: stamped beyond max_future ahead (when localization is enabled)"},
    {"localization.corrections.too_old", "", "refused: older than max_latency or the odometry history (when localization is enabled)"},
    {"localization.corrections.jump", "", "refused: farther than max_jump from the pose believed (when localization is enabled)"},
    {"localization.last_innovation_m", "m", "how far the last fused correction lay from where the body was believed to be in the map (when localization is enabled)"},
    {"target_reached", "", "progress reached the scenario's distance (with no distance: it ran its duration without falling or stalling; on a path: the robot arrived, by its own estimate, within goal_tolerance of the goal as MuJoCo has it)"},
    {"time_to_target_s", "s", "when it reached the target (null when it did not)"},
    {"sim_time_s", "s", "simulated time"},
    {"wall_time_s", "s", "wall-clock time of the whole run"},
    {"real_time_factor", "", "simulated over wall-clock time of the closed loop"},
    {"outside_step_share", "", "share of the closed loop's wall time outside mj_step"},
    {"distance_m", "m", "straight line from the body's start to its end (xy)"},
    {"commanded_speed_mps", "m/s", "mean commanded linear speed while walking"},
    {"mean_speed_mps", "m/s", "distance over walking time"},
    {"lateral_velocity_rms_mps", "m/s", "RMS of the body-frame lateral velocity while walking"},
    {"body_height_p2p_m", "m", "median over whole gait cycles of the body's peak-to-peak height"},
    {"body_height_p2p_detrended_m", "m", "likewise, about the chord from each cycle's first sample to its last: without a slope's climb"},
    {"body_height_p2p_slam_m", "m", "median over the gait cycles the SLAM payload saw whole of its poses' peak-to-peak height, "
                                    "as the paper measured it (null without a payload)"},
    {"tip_tracking_rms_m", "m", "RMS over legs and ticks of commanded minus actual tip position"},
    {"joint_torque_peak_nm", "N·m", "per joint type (coxa, femur, tibia): largest applied torque"},
    {"joint_torque_rms_nm", "N·m", "per joint type: RMS applied torque"},
    {"thermal_load_peak", "", "per joint type: largest SEA thermal state (1 = the continuous rating's)"},
    {"sea_force_peak_n", "N", "per joint type: largest SEA spring force"},
    {"sea_deflection_peak_m", "m", "per joint type: largest SEA spring deflection"},
    {"gait_cycles", "", "gait cycles walked"},
    {"stumbles", "", "swings the closed loop's stumble reflex found blocked, all legs"},
    {"stumbles_per_leg.FL", "", "the same, FL's swings"},
    {"stumbles_per_leg.ML", "", "the same, ML's swings"},
    {"stumbles_per_leg.RL", "", "the same, RL's swings"},
    {"stumbles_per_leg.FR", "", "the same, FR's swings"},
    {"stumbles_per_leg.MR", "", "the same, MR's swings"},
    {"stumbles_per_leg.RR", "", "the same, RR's swings"},
    {"path_following.path_length_m", "m", "the scenario's path (when it gives a path)"},
    {"path_following.cross_track_rms_m", "m", "MuJoCo's body from the path's polyline, from the path's start (when it gives a path)"},
    {"path_following.cross_track_max_m", "m", "the largest of those (when it gives a path)"},
    {"path_following.goal_error_m", "m", "the body from the path's last point at the end (when it gives a path)"},
    {"path_following.goal_reached", "", "that within the path's goal_tolerance (when it gives a path)"},
    {"path_following.time_to_goal_s", "s", "from the path's start to the end, 0 unless reached (when it gives a path)"},
    {"path_following.time_ratio", "", "that over the path's length at its speed, 0 unless reached (when it gives a path)"},
    {"stumble_detection.swings", "", "swings of all legs (runs of ticks out of stance)"},
    {"stumble_detection.blocked", "", "swings MuJoCo had pressed on a face of the ground (normal over 45 deg from vertical) for 20 ms or more in liftoff or midswing"},
    {"stumble_detection.grazes", "", "swings pressed on a face for less than that"},
    {"stumble_detection.grazes_fired", "", "of those, the ones the stumble reflex fired in"},
    {"stumble_detection.found", "", "of those, the ones the stumble reflex fired in"},
    {"stumble_detection.false_alarms", "", "swings the reflex fired in that met no face before their touchdown curve"},
    {"stumble_detection.faces_on_descent", "", "swings that met a face only in their touchdown curve (the reflex does not act there)"},
    {"step_found_peak_m", "m", "the highest step between the feet's grounds the closed loop's swings rose for (0: even ground)"},
    {"wall_contact_s", "s", "MuJoCo: time any part of the robot touched a tunnel's wall"},
    {"wall_touches", "", "MuJoCo: separate touches of a tunnel's wall"},
    {"heading_change_deg", "deg", "body yaw at the end minus at the start of walking (unwrapped)"},
    {"yaw_rate_rms_error_radps", "rad/s", "RMS of world yaw rate minus commanded yaw rate while walking"},
    {"path_length_m", "m", "length of the body's xy path while walking"},
    {"cross_track_rms_m", "m", "RMS distance from the path the commanded twist traces (10 Hz samples)"},
    {"cross_track_max_m", "m", "largest distance from that path"},
    {"progress_m", "m", "how far along the commanded path the body is at the end (the arc length of the path's point nearest to it)"},
    {"commanded_path_m", "m", "length of the path the commanded twist traces"},
    {"progress_ratio", "", "progress_m over commanded_path_m: walking sideways when asked forward, and jitter, add nothing"},
    {"walked_commanded_ratio", "", "path length over the commanded path's length"},
    {"limited_speed_mps", "m/s", "mean speed of the command after the limiter, while walking"},
    {"limited_share", "", "share of walking time the command was limited"},
    {"limited_by", "", "share of walking time the command was limited, per limiter (workspace, joint_speed, invalid)"},
    {"body_roll_rms_deg", "deg", "RMS body roll while walking"},
    {"body_pitch_rms_deg", "deg", "RMS body pitch while walking"},
    {"cost_of_transport", "", "mechanical: the integral of the sum of |torque x joint speed|, over m g path"},
    {"electrical_power_mean_w", "W", "mean electrical power of all drives while walking: motor work (none regenerated) plus copper loss"},
    {"electrical_cost_of_transport", "", "electrical: the integral of the drives' electrical power, over m g path"},
    {"joint_speed.p99_radps", "rad/s", "per joint type, 99th percentile of |joint speed| over legs and walking ticks"},
    {"joint_speed.peak_radps", "rad/s", "per joint type, the largest |joint speed| while walking"},
    {"joint_speed.envelope_p99", "", "per joint type, 99th percentile of |joint speed| over the envelope at its angle "
                                     "(1: the drive's top speed)"},
    {"joint_speed.envelope_peak", "", "per joint type, the largest |joint speed| over the envelope"},
    {"joint_speed.above_envelope_share", "", "per joint type, share of joint-ticks above the envelope"},
    {"contact_detection.precision", "", "of the detector's contact against MuJoCo's, per tick"},
    {"contact_detection.recall", "", "likewise"},
    {"contact_detection.f1", "", "likewise"},
    {"contact_detection.touchdowns", "", "true touchdowns scored"},
    {"contact_detection.missed_touchdowns", "", "true touchdowns the detector did not find in time"},
    {"contact_detection.liftoffs", "", "true liftoffs scored"},
    {"contact_detection.missed_liftoffs", "", "true liftoffs the detector did not find in time"},
    {"contact_detection.impacts", "", "contacts too short to count (bounces, scuffs)"},
    {"contact_detection.touchdown_delay_ms.median", "ms", "detector's touchdown after the true one"},
    {"contact_detection.touchdown_delay_ms.p95", "ms", "likewise, 95th percentile"},
    {"contact_detection.liftoff_delay_ms.median", "ms", "detector's liftoff after the true one"},
    {"contact_detection.liftoff_delay_ms.p95", "ms", "likewise, 95th percentile"},
    {"state_estimation.distance_m", "m", "path length the estimate is scored over"},
    {"state_estimation.translation_drift_percent", "%", "final position error over the distance"},
    {"state_estimation.vertical_drift_m", "m", "final height error"},
    {"state_estimation.yaw_drift_deg_per_m", "deg/m", "final heading error over the distance"},
    {"state_estimation.velocity_rmse_mps", "m/s", "RMS velocity error"},
    {"state_estimation.lateral_velocity_rmse_mps", "m/s", "RMS body-frame lateral velocity error"},
    {"state_estimation.imu_yaw_drift_deg_per_m", "deg/m", "the IMU's own heading error at the end over the distance "
                                                          "(what the estimator should beat)"},
    {"state_estimation.imu_tilt_rms_deg", "deg", "RMS of the IMU's own roll and pitch error"},
    {"state_estimation.heading_error_rms_deg", "deg", "RMS of the estimate's heading error, every tick"},
    {"state_estimation.heading_error_max_deg", "deg", "the estimate's largest heading error"},
    {"state_estimation.heading_error_max_where_imu_within_1deg", "deg",
     "the estimate's largest heading error over the ticks where the IMU's own is within 1° (null if none)"},
    {"state_estimation.imu_heading_error_max_deg", "deg", "the IMU's own largest heading error"},
    {"state_estimation.gyro_floor_heading_error_max_deg", "deg",
     "the largest heading error of the gyro alone, its bias taken as the first stand showed it (null if the run "
     "never stood first)"},
    {"state_estimation.gyro_floor_lateral_drift_max_m", "m",
     "the largest sideways error that heading leaves in an otherwise exact odometry (null likewise)"},
    {"plant.profile", "", "the plant profile's name"},
    {"plant.source", "", "its file"},
    {"plant.body_mass_scale", "", "the body's mass as drawn, over the description's"},
    {"plant.com_offset_m", "m", "the centre of mass's offset as drawn [x, y, z]"},
    {"plant.body_inertia_scale", "", "the body's inertia as drawn, over the description's"},
    {"plant.link_mass_scale", "", "each link's mass as drawn, over the description's (18)"},
    {"plant.link_inertia_scale", "", "each link's inertia as drawn (18)"},
    {"plant.spring_scale", "", "each SEA spring's stiffness as drawn (18)"},
    {"plant.joint_friction_scale", "", "each joint's friction as drawn (18)"},
    {"plant.ground_friction", "", "the foot-ground friction coefficient the run used"},
    {"mujoco_warnings.count", "", "warnings MuJoCo gave"},
    {"mujoco_warnings.first", "", "the first of them"},
    {"faults", "", "one entry per injected fault, below (empty without faults)"},
    {"faults[].type", "", "the injected fault's type"},
    {"faults[].t", "s", "when it struck"},
    {"faults[].leg", "", "its leg (when on a joint)"},
    {"faults[].joint", "", "its joint (when on a joint)"},
    {"faults[].detected", "", "the leg-health monitor found it"},
    {"faults[].detection_delay_s", "s", "after the fault (when detected)"},
    {"faults[].detected_as", "", "the detector that found it (when detected on a joint)"},
    {"faults[].detected_joint", "", "the joint it named (when detected on a joint)"},
    {"faults[].distance_after_m", "m", "walked along the line after it (when on a joint)"},
    {"faults[].speed_after_mps", "m/s", "speed along the line after it (when on a joint)"},
    {"faults[].speed_retained", "", "over the speed before it (when it walked before)"},
    {"faults[].heading_deviation_cm_per_m", "cm/m", "sideways from the line per metre after it (when it walked on)"},
    {"faults[].support_margin_median_before_m", "m", "centre of mass inside the feet, the 3 s before (when walked)"},
    {"faults[].support_margin_median_after_m", "m", "likewise from 1 s after (when walked)"},
    {"faults[].support_margin_p05_after_m", "m", "its 5th percentile (when walked)"},
    {"faults[].fell", "", "the robot fell in the run"},
    {"false_alarms", "", "legs declared failed that no fault explains, below (empty when none)"},
    {"false_alarms[].leg", "", "a leg declared failed that no fault explains (when any)"},
    {"false_alarms[].joint", "", "the joint named (when any)"},
    {"false_alarms[].reason", "", "the detector (when any)"},
    {"false_alarms[].t", "s", "when (when any)"},
    {"video", "", "a video was asked for and written (when --video)"},
    {"video_error", "", "why there is no video (when it failed)"},
};

}  // namespace

const std::vector<MetricDoc>& metricDocs() { return kMetricDocs; }

namespace {

constexpr double kSamplePeriod = 0.1;  // s between path samples for the cross-track error

// Distance from p to the segment a–b.
/// Distance from p to the segment a–b, which runs on past a when `open_start`
/// and past b when `open_end` (the reference's first and last segments: a
/// body ahead of the commanded path's end, or behind its start, is off it
/// along the track, not across).
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, bool open_start,
                       bool open_end) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double lo = open_start ? -std::numeric_limits<double>::infinity() : 0.0;
  const double hi = open_end ? std::numeric_limits<double>::infinity() : 1.0;
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, lo, hi) : 0.0;
  return (a + u * ab - p).norm();
}

// Peak to peak of z about the chord from the cycle's first sample to its
// last: a cycle's height swing without the climb of a slope walked through
// it. (A gait cycle's swing is periodic, so the chord is the climb; a
// least-squares line would tilt with the swing's phase.)
double detrendedPeakToPeak(const std::vector<std::pair<double, double>>& samples) {
  if (samples.size() < 2) return 0.0;
  const auto [t0, z0] = samples.front();
  const auto [t1, z1] = samples.back();
  const double slope = t1 > t0 ? (z1 - z0) / (t1 - t0) : 0.0;
  double lo = 1e18, hi = -1e18;
  for (const auto& [t, z] : samples) {
    const double residual = z - z0 - slope * (t - t0);
    lo = std::min(lo, residual);
    hi = std::max(hi, residual);
  }
  return hi - lo;
}

// The median of the whole cycles' values, the first (the twist ramp) left out when there are others.
double medianOfCycles(const std::vector<double>& per_cycle) {
  std::vector<double> cycles(per_cycle.size() > 1 ? per_cycle.begin() + 1 : per_cycle.begin(), per_cycle.end());
  if (cycles.empty()) return 0.0;
  std::sort(cycles.begin(), cycles.end());
  const std::size_t mid = cycles.size() / 2;
  return cycles.size() % 2 ? cycles[mid] : 0.5 * (cycles[mid - 1] + cycles[mid]);
}

}  // namespace

void MetricsAccumulator::setPath(const ScenarioPath& path) {
  path_score_ = PathScorer(path);
  std::vector<Eigen::Vector2d> polyline;
  for (const auto& w : path.points) polyline.emplace_back(w.x, w.y);
  progress_.followGiven(polyline);
}

void MetricsAccumulator::add(const RunRow& r) {
  contact_.add(r);
  estimation_.add(r);
  for (std::size_t i = 0; i < r.stumble.size(); ++i) stumbles_[i] += r.stumble[i] ? 1 : 0;
  step_found_peak_ = std::max(step_found_peak_, r.step_found);
  stumble_.add(r);
  const Eigen::Vector2d xy = r.body_position.head<2>();
  path_score_.add(r.t, xy);
  if (!started_) {
    start_xy_ = xy;
    started_ = true;
  }
  const double row_dt = r.t - last_t_;
  if (r.wall_contact) {
    wall_contact_ += row_dt;
    if (!wall_before_) ++wall_touches_;
  }
  wall_before_ = r.wall_contact;
  last_xy_ = xy;
  last_t_ = r.t;
  const double cmd_speed = std::hypot(r.command.vx, r.command.vy);
  const double yaw_raw = model::headingOf(r.body_orientation);
  progress_.add(row_dt, r.command, xy, yaw_raw);
  if (!walking_ && (cmd_speed > 0.0 || r.command.wz != 0.0)) {
    walking_ = true;
    walk_start_ = r.t;
    cycle_start_ = r.t;
    yaw_start_ = yaw_ = last_yaw_raw_ = yaw_raw;
    next_sample_ = r.t;
    prev_t_ = r.t;
  }
  if (!walking_) return;
  const double dt = r.t - prev_t_;
  prev_t_ = r.t;
  addPath(r, xy, yaw_raw);
  addEffort(r, dt, cmd_speed);
  joint_speed_.add(r.q, r.qd);
  addCycle(r);
}

// Heading (unwrapped) and yaw-rate tracking; the path walked and the one the
// commanded twist traces, sampled for the cross-track error.
void MetricsAccumulator::addPath(const RunRow& r, const Eigen::Vector2d& xy, double yaw_raw) {
  double dyaw = yaw_raw - last_yaw_raw_;
  dyaw -= 2.0 * model::kPi * std::round(dyaw / (2.0 * model::kPi));
  yaw_ += dyaw;
  last_yaw_raw_ = yaw_raw;
  const double world_yaw_rate = (r.body_orientation * r.body_rate).z();
  sum_yaw_rate_err2_ += (world_yaw_rate - r.command.wz) * (world_yaw_rate - r.command.wz);
  if (walk_ticks_ > 0) path_ += (xy - walk_xy_).norm();
  walk_xy_ = xy;
  // The path the commanded twist traces is progress_'s (path_progress.hpp).
  if (r.t >= next_sample_) {
    ref_samples_.push_back(progress_.reference());
    body_samples_.push_back(xy);
    next_sample_ += kSamplePeriod;
  }
}

// The limiter, the body's roll and pitch, the joints' work and torques, the
// speeds asked and allowed, the tips' tracking.
void MetricsAccumulator::addEffort(const RunRow& r, double dt, double cmd_speed) {
  limiter_ticks_[static_cast<std::size_t>(std::clamp(r.limiter, 0, 3))] += 1;
  // Roll and pitch of the body (ZYX), and the joints' mechanical work.
  const Eigen::Quaterniond& q = r.body_orientation;
  const double roll = std::atan2(2.0 * (q.w() * q.x() + q.y() * q.z()), 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
  const double pitch = std::asin(std::clamp(2.0 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0));
  sum_roll2_ += roll * roll;
  sum_pitch2_ += pitch * pitch;
  for (int j = 0; j < plant::kNumJoints; ++j) work_ += std::abs(r.tau[j] * r.qd[j]) * dt;
  electrical_energy_ += r.electrical_power * dt;

  ++walk_ticks_;
  sum_cmd_speed_ += cmd_speed;
  sum_limited_speed_ += cmd_speed * r.limit_scale;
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
}

// Body height's peak-to-peak per gait cycle.
void MetricsAccumulator::addCycle(const RunRow& r) {
  // Gait cycles of 1/f from the start of walking, f the gait clock's (the
  // closed loop raises it for a fast command), else the scenario's.
  const double cycle = 1.0 / (r.step_frequency > 0.0 ? r.step_frequency : frequency_);
  // A microsecond's slack: the simulated clock is a sum of ticks, so a
  // boundary that falls on a tick must not depend on its rounding.
  constexpr double kTimeSlack = 1e-6;  // s, far below a 1.25 ms tick
  if (r.t - cycle_start_ >= cycle - kTimeSlack) {
    cycle_p2p_.push_back(cycle_max_ - cycle_min_);
    cycle_detrended_p2p_.push_back(detrendedPeakToPeak(cycle_samples_));
    if (slam_whole_ && slam_max_ >= slam_min_) cycle_slam_p2p_.push_back(slam_max_ - slam_min_);
    slam_min_ = 1e9;
    slam_max_ = -1e9;
    slam_whole_ = true;
    cycle_samples_.clear();
    cycle_start_ += cycle;
    cycle_min_ = 1e9;
    cycle_max_ = -1e9;
  }
  cycle_min_ = std::min(cycle_min_, r.body_position.z());
  cycle_max_ = std::max(cycle_max_, r.body_position.z());
  cycle_samples_.emplace_back(r.t, r.body_position.z());
  // The payload's height, over cycles it saw whole (a dropout spoils one).
  slam_whole_ = slam_whole_ && r.slam_valid;
  if (r.slam_valid) {
    slam_min_ = std::min(slam_min_, r.slam_position.z());
    slam_max_ = std::max(slam_max_, r.slam_position.z());
  }
}

void MetricsAccumulator::addActuators(const std::array<double, 18>& force, const std::array<double, 18>& deflection) {
  for (std::size_t j = 0; j < force.size(); ++j) {
    force_peak_[j % 3] = std::max(force_peak_[j % 3], std::abs(force[j]));
    deflection_peak_[j % 3] = std::max(deflection_peak_[j % 3], std::abs(deflection[j]));
  }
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
    m.limited_speed_mps = sum_limited_speed_ / n;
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
  m.sea_force_peak_n = force_peak_;
  m.sea_deflection_peak_m = deflection_peak_;
  m.joint_speed = joint_speed_.finish();
  m.stumbles = stumbles_;
  m.step_found_peak_m = step_found_peak_;
  m.wall_contact_s = wall_contact_;
  m.wall_touches = wall_touches_;
  m.stumble = stumble_.finish();
  m.path = path_score_.finish();
  if (walk_ticks_ > 0) {
    const double n = static_cast<double>(walk_ticks_);
    m.heading_change_deg = model::degrees(yaw_ - yaw_start_);
    m.yaw_rate_rms_error_radps = std::sqrt(sum_yaw_rate_err2_ / n);
    m.path_length_m = path_;
    m.walked_commanded_ratio = progress_.commanded() > 0.0 ? path_ / progress_.commanded() : 0.0;
    m.progress_m = progress_.progress();
    m.commanded_path_m = progress_.commanded();
    m.progress_ratio = progress_.ratio();
    m.limited_share = 1.0 - static_cast<double>(limiter_ticks_[0]) / n;
    static constexpr const char* kNames[4] = {"none", "workspace", "joint_speed", "invalid"};
    for (std::size_t k = 1; k < 4; ++k) {
      if (limiter_ticks_[k] > 0) m.limited_by[kNames[k]] = static_cast<double>(limiter_ticks_[k]) / n;
    }
    m.body_roll_rms_deg = model::degrees(std::sqrt(sum_roll2_ / n));
    m.body_pitch_rms_deg = model::degrees(std::sqrt(sum_pitch2_ / n));
    m.cost_of_transport = path_ > 0.0 ? work_ / (mass_ * model::kGravity * path_) : 0.0;
    m.electrical_cost_of_transport = path_ > 0.0 ? electrical_energy_ / (mass_ * model::kGravity * path_) : 0.0;
    const double walk_time = last_t_ - walk_start_;
    m.electrical_power_mean_w = walk_time > 0.0 ? electrical_energy_ / walk_time : 0.0;
    // Cross-track: each body sample against the reference polyline near the
    // last match (the body lags or leads the reference; it never jumps).
    double sum2 = 0.0;
    std::size_t j = 0;
    constexpr std::size_t kWindow = 600;  // samples: a minute of lag or lead
    for (const auto& p : body_samples_) {
      double best = 1e18;
      std::size_t best_j = j;
      const std::size_t lo = j > kWindow ? j - kWindow : 0;
      const std::size_t hi = std::min(ref_samples_.size(), j + kWindow);
      for (std::size_t k = lo; k + 1 < hi; ++k) {
        const double d = segmentDistance(p, ref_samples_[k], ref_samples_[k + 1], k == 0, k + 2 == ref_samples_.size());
        if (d < best) {
          best = d;
          best_j = k;
        }
      }
      if (ref_samples_.size() == 1) best = (p - ref_samples_[0]).norm();
      j = best_j;
      sum2 += best * best;
      m.cross_track_max_m = std::max(m.cross_track_max_m, best);
    }
    if (!body_samples_.empty()) m.cross_track_rms_m = std::sqrt(sum2 / static_cast<double>(body_samples_.size()));
  }
  // The first cycle holds the start (the twist ramp): left out when there are others.
  m.gait_cycles = static_cast<int>(cycle_p2p_.size() > 1 ? cycle_p2p_.size() - 1 : cycle_p2p_.size());
  m.body_height_p2p_m = medianOfCycles(cycle_p2p_);
  m.body_height_p2p_detrended_m = medianOfCycles(cycle_detrended_p2p_);
  m.body_height_p2p_slam_m =
      cycle_slam_p2p_.size() > 1 ? medianOfCycles(cycle_slam_p2p_) : std::numeric_limits<double>::quiet_NaN();
  m.contact = contact_.finish();
  m.estimation = estimation_.finish();
  return m;
}

}  // namespace leggo::experiment
