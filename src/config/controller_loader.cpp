#include "leggo/config/controller_loader.hpp"

#include "leggo/config/yaml_section.hpp"

#include <string>

namespace leggo::config {
namespace {

locomotion::LocomotionParams readLocomotion(Section s) {
  locomotion::LocomotionParams p;
  p.swing_height = s.number("swing_height", {0.005, 1.0}, "m", "foot clearance at mid-swing");
  p.min_frequency = s.number("min_frequency", {0.05, 10.0}, "Hz", "lowest step frequency");
  p.max_frequency = s.number("max_frequency", {0.05, 10.0}, "Hz", "highest step frequency");
  if (p.max_frequency < p.min_frequency) s.fail("max_frequency", "must not be below min_frequency");
  p.step_frequency = s.number("step_frequency", {p.min_frequency, p.max_frequency}, "Hz",
                              "step frequency until a command sets another");
  p.frequency_rate = s.number("frequency_rate", {0.01, 100.0}, "Hz/s", "largest rate of change of the step frequency");
  p.linear_acceleration = s.number("linear_acceleration", {0.01, 100.0}, "m/s²",
                                   "limit on the commanded linear velocity's rate of change");
  p.angular_acceleration = s.number("angular_acceleration", {0.01, 100.0}, "rad/s²",
                                    "limit on the commanded yaw rate's rate of change");
  p.linear_jerk = s.number("linear_jerk", {0.1, 10000.0}, "m/s³",
                           "limit on the rate of change of the commanded linear acceleration");
  p.angular_jerk = s.number("angular_jerk", {0.1, 10000.0}, "rad/s³",
                            "limit on the rate of change of the commanded yaw acceleration");
  p.transition_cycles = s.number("transition_cycles", {1.0, 100.0}, "cycles",
                                 "step cycles a gait change blends over");
  p.stride_margin = s.number("stride_margin", {0.01, 1.0}, "",
                             "share of the tip workspace one stance may use");
  p.speed_margin = s.number("speed_margin", {0.01, 1.0}, "",
                            "share of the joint-speed-limited top speed allowed");
  p.stance_height = s.numberOr("stance_height", 0.0, {0.02, 5.0}, "m",
                               "body height above ground (absent: the robot description's)");
  s.finish();
  return p;
}

locomotion::TerrainParams readTerrain(Section s, double swing_height) {
  locomotion::TerrainParams p;
  p.reach_depth = s.number("reach_depth", {0.0, 0.5}, "m", "how far below its planned foothold a late foot reaches");
  p.reach_speed = s.number("reach_speed", {0.01, 5.0}, "m/s", "how fast a late foot reaches down");
  p.touchdown_speed = s.number("touchdown_speed", {0.0, 2.0}, "m/s", "how fast a swing still moves down as it reaches its foothold");
  p.contact_dwell = s.number("contact_dwell", {0.0, 0.5}, "s", "how long a contact must last to count as the ground");
  p.late_after = s.number("late_after", {0.0, 0.5}, "s", "after the planned touchdown, with no contact, before a foot reaches on down");
  p.posture_speed = s.number("posture_speed", {0.001, 5.0}, "m/s", "how fast a standing foot moves to the height its ground asks");
  p.walk_plane_share = s.number("walk_plane_share", {0.0, 1.0}, "", "share of the walk plane's slope the body poses to");
  p.walk_plane_max_tilt = s.number("walk_plane_max_tilt", {0.0, 0.7}, "rad", "the most the body tilts to the walk plane");
  p.walk_plane_time = s.number("walk_plane_time", {0.01, 10.0}, "s", "time constant of the body's posing to a new walk plane");
  p.step_clearance = s.number("step_clearance", {0.0, 0.5}, "m", "how far a swing's apex clears the highest step found lately");
  p.swing_height_max = s.number("swing_height_max", {0.005, 1.0}, "m", "the highest swing apex the step adaptation and the stumble reflex ask for");
  if (p.swing_height_max < swing_height)
    s.fail("swing_height_max", "must not be below locomotion.swing_height (" + std::to_string(swing_height) + " m)");
  p.step_memory = s.number("step_memory", {0.01, 60.0}, "s", "time constant a step found is forgotten with on even ground");
  p.stumble_lag = s.number("stumble_lag", {0.001, 0.5}, "m", "how far a swinging foot behind its command along its way means it is blocked");
  p.stumble_dwell = s.number("stumble_dwell", {0.0, 0.5}, "s", "how long that force must last to count as a stumble");
  p.stumble_raise = s.number("stumble_raise", {0.0, 0.5}, "m", "how much a blocked swing's apex is raised by, per stumble");
  s.finish();
  return p;
}

control::ContactDetectorParams readContact(Section s) {
  control::ContactDetectorParams p;
  p.torque_filter = s.number("torque_filter", {1.0, 1000.0}, "Hz", "low-pass on the external joint torque estimate");
  p.touchdown_force = s.number("touchdown_force", {1.0, 5000.0}, "N", "estimated normal force that means contact");
  p.liftoff_force = s.number("liftoff_force", nonNegative(5000.0), "N", "estimated normal force below which a foot is off");
  if (p.liftoff_force >= p.touchdown_force) s.fail("liftoff_force", "must be below touchdown_force (hysteresis)");
  p.phase_prior = s.number("phase_prior", {0.5, 1.0, true, true}, "",
                           "contact probability a stance phase alone gives (swing: 1 minus it)");
  p.joint_coulomb = s.number("joint_coulomb", nonNegative(50.0), "N·m", "the joints' nominal Coulomb friction");
  p.joint_viscous = s.number("joint_viscous", nonNegative(50.0), "N·m·s/rad", "the joints' nominal viscous friction");
  p.friction_speed = s.number("friction_speed", {1e-4, 10.0}, "rad/s", "joint speed below which Coulomb friction fades");
  s.finish();
  return p;
}

control::StateEstimatorParams readEstimator(Section s) {
  control::StateEstimatorParams p;
  p.acceleration_noise = s.number("acceleration_noise", {1e-6, 100.0}, "m/s²/√Hz",
                                  "noise density of the IMU-propagated body acceleration");
  p.foot_drift = s.number("foot_drift", {1e-6, 10.0}, "m/√s", "random walk of a foot in contact (slip)");
  p.foot_position_noise = s.number("foot_position_noise", {1e-5, 1.0}, "m", "of a foot's kinematic position");
  p.foot_velocity_noise = s.number("foot_velocity_noise", {1e-5, 10.0}, "m/s",
                                   "of the body velocity one still foot gives");
  p.settle_time = s.number("settle_time", nonNegative(1.0), "s", "after touchdown before a foot anchors the estimate");
  p.innovation_gate = s.number("innovation_gate", {1.0, 1e6}, "",
                               "squared Mahalanobis length beyond which a correction is refused");
  p.slip_ratio = s.number("slip_ratio", {0.05, 10.0}, "",
                          "a standing foot whose ground force leans further from the vertical corrects nothing");
  p.still_joint_speed = s.number("still_joint_speed", {1e-4, 10.0}, "rad/s",
                                 "every joint slower and every foot down: the body is still (gyro bias measured)");
  p.still_averaging = s.number("still_averaging", {0.01, 10.0}, "s", "time constant of the joint speeds' average");
  if (p.still_averaging < p.settle_time) s.fail("still_averaging", "must be at least settle_time");
  p.heading_noise = s.number("heading_noise", {1e-7, 1.0}, "rad/√s", "random walk of the IMU's heading");
  p.yaw_bias_prior = s.number("yaw_bias_prior", {1e-7, 1.0}, "rad/s",
                              "spread of the vertical gyro bias left after standing still");
  p.yaw_bias_drift = s.number("yaw_bias_drift", nonNegative(1.0), "rad/s/√s", "random walk of the gyro bias");
  p.feet_correct_heading =
      s.boolean("feet_correct_heading", "the stance feet may turn the heading and the vertical gyro bias");
  p.filter = readEstimatorFilter(s, "filter", "the filter: linear_kf or invariant_ekf");
  Section e = s.section("invariant_ekf", "the invariant EKF's own noise and priors");
  control::InvariantEkfParams& i = p.invariant;
  i.accel_noise = e.number("accel_noise", {1e-6, 100.0}, "m/s²/√Hz",
                           "of the specific-force sample as the filter uses it");
  i.gyro_noise = e.number("gyro_noise", {1e-7, 1.0}, "rad/s/√Hz", "of the gyro sample as the filter uses it");
  i.still_gyro_noise = e.number("still_gyro_noise", {1e-7, 1.0}, "rad/s",
                                "of one gyro sample measuring its bias while the robot stands still");
  i.gyro_bias_prior = e.number("gyro_bias_prior", {1e-7, 1.0}, "rad/s", "spread of each gyro bias at the start");
  i.gyro_bias_drift = e.number("gyro_bias_drift", nonNegative(1.0), "rad/s/√s", "random walk of the gyro bias");
  i.accel_bias_prior = e.number("accel_bias_prior", {1e-6, 10.0}, "m/s²",
                                "spread of each accelerometer bias at the start");
  i.accel_bias_drift = e.number("accel_bias_drift", nonNegative(10.0), "m/s²/√s",
                                "random walk of the accelerometer bias");
  i.tilt_prior = e.number("tilt_prior", {1e-5, 0.5}, "rad", "spread of the IMU's roll and pitch at the start");
  e.finish();
  s.finish();
  return p;
}

control::BodyFeedbackParams readBodyFeedback(Section s) {
  control::BodyFeedbackParams p;
  p.height_stiffness = s.number("height_stiffness", nonNegative(1e6), "N/m", "body height error to vertical force");
  p.height_damping = s.number("height_damping", nonNegative(1e5), "N·s/m", "vertical velocity to force");
  p.velocity_gain = s.number("velocity_gain", nonNegative(1e5), "N·s/m", "horizontal velocity error to force");
  p.attitude_stiffness = s.number("attitude_stiffness", nonNegative(1e5), "N·m/rad", "roll and pitch to moment");
  p.attitude_damping = s.number("attitude_damping", nonNegative(1e4), "N·m·s/rad", "roll and pitch rate to moment");
  p.yaw_rate_gain = s.number("yaw_rate_gain", nonNegative(1e4), "N·m·s/rad", "yaw rate error to moment");
  s.finish();
  return p;
}

control::TrackHoldParams readTrackHold(Section s, double control_rate) {
  control::TrackHoldParams p;
  p.heading_gain = s.number("heading_gain", nonNegative(100.0), "1/s", "heading error to yaw rate");
  p.cross_track_gain = s.number("cross_track_gain", nonNegative(100.0), "1/s", "sideways offset to sideways speed");
  p.max_yaw_rate = s.number("max_yaw_rate", nonNegative(5.0), "rad/s", "largest yaw-rate correction");
  p.max_lateral_speed = s.number("max_lateral_speed", nonNegative(2.0), "m/s", "largest sideways correction");
  // At least one control tick (0 corrected every tick against a filtered
  // estimate and walked 0.009 of 0.5 m/s).
  p.update_interval = s.number("update_interval", {1.0 / control_rate, 10.0}, "s", "time between corrections");
  s.finish();
  return p;
}

control::PathFollowerParams readPathFollower(Section s, double control_rate) {
  control::PathFollowerParams p;
  p.lookahead = s.number("lookahead", {0.05, 20.0}, "m", "how far along the path the carrot runs");
  p.max_lateral_acceleration =
      s.number("max_lateral_acceleration", {0.01, 20.0}, "m/s²", "speed squared times the path's curvature");
  p.max_yaw_rate = s.number("max_yaw_rate", {0.01, 10.0}, "rad/s", "largest yaw rate the follower asks");
  p.heading_gain = s.number("heading_gain", {0.01, 100.0}, "1/s", "heading error to yaw rate");
  p.goal_deceleration = s.number("goal_deceleration", {0.01, 20.0}, "m/s²", "slowing before the goal");
  p.heading_tolerance = s.number("heading_tolerance", {1e-4, 3.2}, "rad", "the goal's heading counts as reached");
  p.update_interval = s.number("update_interval", {1.0 / control_rate, 10.0}, "s", "time between new twists");
  s.finish();
  return p;
}

control::LegHealthParams readLegHealth(Section s, double control_rate) {
  control::LegHealthParams p;
  p.torque_residual = s.number("torque_residual", {0.01, 500.0}, "N·m", "torque residual allowed at zero torque");
  p.torque_residual_share = s.number("torque_residual_share", {0.0, 1.0}, "",
                                     "share of the expected torque added to the allowance");
  p.torque_persist = s.number("torque_persist", {0.005, 5.0}, "s", "how long the residual must stay out");
  p.latency_ticks = static_cast<int>(s.integer("latency_ticks", 0, control::JointWatch::kMaxLatency, "ticks",
                                               "control ticks from a command to its measured torque"));
  p.steady_residual = s.number("steady_residual", {0.01, 500.0}, "N·m", "steady torque residual allowed at zero torque");
  p.steady_residual_share = s.number("steady_residual_share", {0.0, 1.0}, "",
                                     "share of the expected torque added to the steady allowance");
  p.steady_rate = s.number("steady_rate", {0.01, 1e5}, "N·m/s", "an expected torque changing slower is steady");
  // The monitor keeps kMaxSteadyWindow ticks of the expected torque.
  const double window_max = control::JointWatch::kMaxSteadyWindow / control_rate;
  p.steady_window = s.number("steady_window", {1.0 / control_rate, window_max}, "s",
                             "window over which steady_rate is measured (1 to " +
                                 std::to_string(control::JointWatch::kMaxSteadyWindow) + " control ticks)");
  p.steady_persist = s.number("steady_persist", {0.005, 5.0}, "s", "how long the steady residual must stay out");
  p.steady_speed_share = s.number("steady_speed_share", {0.0, 1.0}, "",
                                  "of the joint's rated top speed: a faster joint rests the steady check");
  p.saturation_hold = s.number("saturation_hold", {0.0, 5.0}, "s",
                               "the steady check rests this long after a command past the drive's limit");
  p.rate_factor = s.number("rate_factor", {1.0, 100.0}, "", "of the rated top speed: a faster reading is implausible");
  p.rate_events = static_cast<int>(s.integer("rate_events", 1, 1000, "", "implausible steps in rate_window that fail a joint"));
  p.rate_window = s.number("rate_window", {0.001, 5.0}, "s", "window for rate_events");
  p.range_margin = s.number("range_margin", {0.0, 3.2}, "rad", "beyond the joint limits a reading may lie");
  p.frozen_travel = s.number("frozen_travel", {1e-4, 10.0}, "rad", "asked travel with an unchanged reading");
  p.imu_timeout = s.number("imu_timeout", {0.005, 10.0}, "s", "without a new IMU sample");
  p.react = s.boolean("react", "closed loop: park the first failed leg and walk on five");
  p.park_lift = s.number("park_lift", nonNegative(0.5), "m", "height above its nominal foothold a parked foot is held");
  p.park_time = s.number("park_time", {0.05, 10.0}, "s", "time to lift a failed leg to its park");
  p.park_body_shift = s.number("park_body_shift", {0.0, 1.0}, "",
                               "share of the way the body moves towards the centre of the five remaining footholds");
  s.finish();
  return p;
}

control::TipControllerParams readTip(Section s) {
  control::TipControllerParams p;
  {
    Section imp = s.section("impedance", "task-frame impedance gains, body axes x, y, z");
    p.impedance.kp = imp.vector3("kp", nonNegative(1e6), "N/m", "stiffness per axis");
    p.impedance.kv = imp.vector3("kv", nonNegative(1e5), "N·s/m", "damping per axis");
    imp.finish();
  }
  p.inverse_dynamics = s.boolean("inverse_dynamics", "add the legs' inverse dynamics torques");
  p.stance_forces = s.boolean("stance_forces", "add the stance force solver's torques");
  p.load_transition = s.number("load_transition", {0.0, 0.5}, "",
                               "share of stance over which a foot's load ramps in and out");
  p.payload = s.number("payload", nonNegative(100.0), "kg", "payload the stance forces carry");
  {
    Section sol = s.section("solver", "stance force solver");
    p.solver.damping = sol.number("damping", {1e-9, 1e3}, "", "damped least-squares damping");
    p.solver.tolerance = sol.number("tolerance", {1e-6, 1e3}, "N, N·m",
                                    "largest wrench residual still counted as balanced");
    p.solver.friction = sol.number("friction", {0.01, 10.0}, "", "foot-ground friction coefficient");
    sol.finish();
  }
  s.finish();
  return p;
}

RuntimeSettings readRuntime(Section s) {
  RuntimeSettings r;
  r.machine.transition_time = s.number("transition_time", {0.5, 60.0}, "s", "time to stand up or sit down");
  r.machine.sit_height = s.number("sit_height", {0.05, 2.0}, "m", "body above ground when sitting");
  r.machine.estop_damping = s.number("estop_damping", {0.0, 100.0}, "N·m·s/rad", "joint damping in EStop");
  r.machine.max_tilt = s.number("max_tilt", {0.05, 1.5}, "rad", "roll or pitch that stops the robot");
  r.machine.joint_margin = s.number("joint_margin", {0.0, 1.0}, "rad", "beyond a joint's range that stops the robot");
  r.command.max_linear = s.number("max_linear_speed", {0.01, 10.0}, "m/s", "cmd_vel linear speed clamp");
  r.command.max_angular = s.number("max_yaw_rate", {0.01, 10.0}, "rad/s", "cmd_vel yaw rate clamp");
  r.command.timeout = s.number("command_timeout", {0.01, 10.0}, "s", "silence on cmd_vel that stops the robot");
  r.takeover_after = s.number("takeover_after", {0.01, 10.0}, "s", "silence before another cmd_vel writer may take over");
  r.driver_timeout_periods = static_cast<int>(
      s.integer("driver_timeout_periods", 1, 100, "periods", "age of a hardware driver's newest state that stops the robot"));
  r.path_speed = s.number("path_speed", {0.01, 5.0}, "m/s", "speed along a goal or plan that arrives over DDS");
  r.goal_tolerance = s.number("goal_tolerance", {0.01, 5.0}, "m", "a DDS goal or plan is reached within this");
  s.finish();
  return r;
}

control::PerceptionParams readPerception(Section s) {
  control::PerceptionParams p;
  p.enabled = s.boolean("enabled", "closed loop: footholds and swing apexes from the lidar's elevation map");
  p.resolution = s.number("resolution", {0.005, 0.5}, "m", "the elevation map's cell");
  p.min_step = s.number("min_step", nonNegative(0.5), "m",
                        "a map height within this of the ground a leg last found is taken for that ground");
  p.edge_margin = s.number("edge_margin", nonNegative(0.3), "m",
                           "ground this far from a foothold's centre that makes an edge of it");
  p.edge_step = s.number("edge_step", {0.005, 0.5}, "m", "a height change around a foothold that makes an edge");
  p.edge_shift_max = s.number("edge_shift_max", nonNegative(0.3), "m",
                              "the farthest a foothold is moved along the swing's way to stand off an edge");
  s.finish();
  return p;
}

control::MapLocalizerParams readLocalization(Section s, double control_rate) {
  control::MapLocalizerParams p;
  p.enabled = s.boolean("enabled", "pose corrections (a SLAM's) fused into a map -> odom transform");
  // The odometry history must reach back max_latency at the control rate.
  const double longest = 0.9 * static_cast<double>(control::MapLocalizerData::kHistory) / control_rate;
  p.max_latency = s.number("max_latency", {0.0, longest}, "s", "the oldest pose correction taken");
  p.max_future = s.number("max_future", nonNegative(1.0), "s", "how far ahead of now a correction's stamp may lie");
  p.max_jump = s.number("max_jump", {0.01, 1000.0}, "m", "farthest a correction may lie from the pose believed");
  p.position_drift = s.number("position_drift", {1e-6, 10.0}, "m/√m", "the odometry's drift per metre walked, per axis");
  p.yaw_drift = s.number("yaw_drift", {1e-7, 1.0}, "rad/√m", "the odometry's heading drift per metre walked");
  p.turn_drift = s.number("turn_drift", nonNegative(1.0), "rad/√rad", "the odometry's heading drift per radian turned");
  // Above zero: standing for ever must not make the transform certain.
  p.gyro_drift = s.number("gyro_drift", {1e-9, 0.1}, "rad/√s", "the odometry's heading drift with time, standing");
  s.finish();
  return p;
}

ControllerConfig build(Section root) {
  ControllerConfig c;
  // Below 200 Hz the impedance loop cannot track a step (10 Hz gave 0.42 m
  // tip error); above 4 kHz no drive or IMU of this class keeps up.
  c.mode = readControllerMode(root, "paper (the paper's open-loop controller) or closed_loop");
  c.control_rate = root.number("control_rate", {200.0, 4000.0}, "Hz", "control loop rate");
  c.locomotion = readLocomotion(root.section("locomotion", "Locomotion Engine parameters"));
  c.locomotion.terrain = readTerrain(root.section("terrain_adaptation", "closed loop: swings that meet the ground early or late"),
                                    c.locomotion.swing_height);
  c.tip = readTip(root.section("tip_controller", "Tip Controller parameters"));
  c.contact = readContact(root.section("contact_detector", "touchdown and liftoff from the SEA torques"));
  c.estimator = readEstimator(root.section("state_estimator", "body state from the IMU and the stance legs"));
  c.body_feedback = readBodyFeedback(root.section("body_feedback", "closed loop: body wrench from the state estimate"));
  c.track_hold = readTrackHold(root.section("track_hold", "closed loop: heading and track against the state estimate"),
                               c.control_rate);
  c.path_follower = readPathFollower(root.section("path_follower", "a path turned into twists, against the state estimate"),
                                     c.control_rate);
  c.health = readLegHealth(root.section("leg_health", "leg failure detection from joint encoders and SEA torques"),
                           c.control_rate);
  c.runtime = readRuntime(root.section("runtime", "leggo serve's safety and command limits"));
  c.perception = readPerception(root.section("perception", "closed loop: the lidar's height scans in an elevation map"));
  c.localization = readLocalization(root.section("localization", "pose corrections from outside (SLAM), REP 105"),
                                    c.control_rate);
  root.finish();
  return c;
}

}  // namespace

control::EstimatorFilter readEstimatorFilter(Section& section, const std::string& key, const std::string& description) {
  const std::string name = section.text(key, description);
  const auto filter = control::estimatorFilterNamed(name);
  if (!filter) section.fail(key, "must be linear_kf or invariant_ekf, not '" + name + "'");
  return *filter;
}

control::ControllerMode readControllerMode(Section& section, const std::string& description) {
  const std::string name = section.text("mode", description);
  const auto mode = control::controllerModeNamed(name);
  if (!mode) section.fail("mode", "must be paper or closed_loop, not '" + name + "'");
  return *mode;
}

ControllerConfig loadController(const std::string& path, const Overrides& overrides) {
  return Section::loadOverridden(path, overrides, [](Section s) { return build(std::move(s)); });
}

ControllerConfig loadControllerFromString(const std::string& text, const std::string& name) {
  return build(Section::parseString(text, name));
}

}  // namespace leggo::config
