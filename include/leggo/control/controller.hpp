#pragma once
// The whole controller: Locomotion Engine plus Tip Controller, one object,
// one call per control tick:
//     tick(const PlantState&, const Twist&, JointCommand&)
// In ControllerMode::Paper it is the paper's: a feed-forward central
// pattern generator with per-leg task-frame impedance, inverse dynamics and
// stance forces, using the joints' measured positions and velocities and
// nothing else from the plant (no body-attitude feedback). In
// ControllerMode::ClosedLoop the stance forces also carry a body wrench
// from the state estimate (body_feedback.hpp), the command is corrected back
// to the heading and track it walks (track_hold.hpp) and a command the step
// frequency cannot walk raises the frequency, and swings end on the detected
// contacts (terrain adaptation). It also runs the contact detector on the
// measured SEA torques and the state estimator (IMU and leg kinematics)
// every tick, for the closed loop, the odometry and the logs; the paper's
// control law uses neither. In either mode, a path (setPath) is walked by
// the path follower instead of the command, and pose corrections from
// outside (correctPose) keep a map → odom transform; both steer by the
// estimate in the map (path_follower.hpp, map_localizer.hpp). Construction
// allocates; tick() does not allocate, throw or log.

#include <span>
#include <string_view>

#include "leggo/control/contact_detector.hpp"
#include "leggo/control/elevation_map.hpp"
#include "leggo/control/controller_params.hpp"
#include "leggo/control/invariant_ekf.hpp"
#include "leggo/control/leg_health.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/control/tip_controller.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

class Controller {
 public:
  /// Throws std::invalid_argument for an unknown gait. `robot` must outlive
  /// the controller; `gaits` is copied, with the five-leg gaits added.
  Controller(const model::RobotModel& robot, const ControllerParams& params, const gait::GaitTable& gaits,
             std::string_view gait);

  /// One control tick. While a path is being followed (setPath), the path
  /// follower's twist is walked and `command` is not.
  void tick(const plant::PlantState& state, const trajectory::Twist& command, plant::JointCommand& out);
  /// Follow `points` (map frame: see mapEstimate()) at `speed` m/s to within
  /// `goal_tolerance` m of the last, instead of the command (path_follower.hpp);
  /// a refused path (PathError other than None) changes nothing. No
  /// allocation. The track hold rests while a path is followed: the follower
  /// closes its own loop on the body's position.
  PathError setPath(std::span<const Waypoint> points, double speed, double goal_tolerance);
  /// A pose of the body in the map from outside (a SLAM's), taken at its
  /// stamp, fused into the map → odom transform at time `now` or refused
  /// (map_localizer.hpp; Disabled unless localization.enabled). The
  /// odometry, estimate(), is never changed by it. No allocation.
  CorrectionResult correctPose(const PoseCorrection& correction, double now);
  /// An initial pose: the body is at `pose` (x, y, yaw) in the map now, with `covariance`.
  void setMapPose(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance);
  /// The body in the map frame: the estimate through the map → odom
  /// transform (the estimate itself before one is set). The path follower
  /// and the track hold steer by it; paths are in the map frame.
  const BodyEstimate& mapEstimate() const { return map_estimate_; }
  const MapLocalizerData& localizer() const { return localizer_; }
  void clearPath() { control::clearPath(path_); }
  /// The path follower: whether it is following, has arrived, where the body is on the path.
  const PathFollowerData& path() const { return path_; }
  /// A scan of the ground from the lidar (perception, closed loop; ignored
  /// otherwise): into the elevation map, placed where the state estimate
  /// had the body when the scan was taken (its velocity run back over the
  /// scan's age; its turn over that time, tens of milliseconds, is left out).
  void setHeightScan(const plant::HeightScan& scan, double now);
  const ElevationMapData& elevationMap() const { return map_; }
  /// The contact detector and the state estimator alone, for a tick in
  /// which something else commands the joints (standing up, sitting, a safe
  /// stop): the odometry keeps running. Every foot's gait phase is stance.
  void estimateOnly(const plant::PlantState& state);

  double period() const { return 1.0 / params_.control_rate; }
  const locomotion::LocomotionModel& locomotionModel() const { return loco_model_; }
  locomotion::LocomotionData& locomotionData() { return loco_data_; }
  const locomotion::LocomotionData& locomotionData() const { return loco_data_; }
  const locomotion::LocomotionOutput& locomotionOutput() const { return loco_; }
  const TipController& tipController() const { return tip_; }
  /// Each foot's contact as the SEA torques tell it (computed every tick;
  /// the paper's controller does not use it).
  const LegContacts& contacts() const { return contact_data_.legs; }
  /// Each leg's health as proprioception tells it (updated every walking tick).
  const LegHealthData& health() const { return health_data_; }
  /// The leg parked after its failure (closed loop), or −1.
  int parkedLeg() const { return parked_; }
  /// The body's estimated state (the robot's odometry), updated every tick.
  const BodyEstimate& estimate() const {
    return params_.estimator.filter == EstimatorFilter::InvariantEkf ? ekf_data_.body : estimator_data_.body;
  }
  TipController& tipController() { return tip_; }
  /// The legs' kinematics at the joints last measured (by tick() or estimateOnly()).
  const MeasuredLegs& measuredLegs() const { return measured_; }
  const ControllerParams& params() const { return params_; }

  /// The joint positions of the nominal stance (IK of the nominal footholds).
  plant::JointVector standingPosture() const;

 private:
  const model::RobotModel& robot_;
  model::JointSpeedEnvelope joint_speeds_;  // how fast each joint can turn
  ControllerParams params_;
  gait::GaitTable gaits_;  // the given table and a five-leg gait per leg (five_leg_gaits.hpp)
  locomotion::LocomotionModel loco_model_;
  locomotion::LocomotionData loco_data_;
  TipController tip_;
  ContactDetectorModel contact_model_;
  ContactDetectorData contact_data_;
  StateEstimatorModel estimator_model_;  // both filters' (state_estimator.filter chooses which runs)
  StateEstimatorData estimator_data_;
  InvariantEkfData ekf_data_;
  TrackHoldData track_;
  PathFollowerData path_;
  MapLocalizerData localizer_;
  BodyEstimate map_estimate_;  // estimate() in the map frame, updated with it
  LegHealthModel health_model_;
  LegHealthData health_data_;
  plant::JointVector sent_ = plant::JointVector::Zero();        // last tick's command, what the drives act on
  plant::JointVector asked_rate_ = plant::JointVector::Zero();  // joint rates the commanded feet ask for
  bool estimate_only_ = true;  // the last call was estimateOnly(): the joints' commands came from elsewhere
  // The reaction to a failed leg: which leg is parked (−1 none), where its
  // foot was when it began and where it goes, how long ago, and each leg's
  // five-leg gait.
  int parked_ = -1;
  Eigen::Vector3d park_from_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d park_to_ = Eigen::Vector3d::Zero();
  double park_elapsed_ = 0.0;
  Eigen::Vector3d body_shift_ = Eigen::Vector3d::Zero();    ///< m, body frame: where the body goes over the five feet
  Eigen::Vector3d shift_now_ = Eigen::Vector3d::Zero();     ///< m, how far it has gone (the feet moved back by it)
  std::array<int, model::kNumLegs> five_leg_gait_{};
  void parkNewlyFailedLeg();  // and switch to its five-leg gait
  void commandParkedLeg();    // this tick's command for it
  std::array<gait::Signal, model::kNumLegs> phase_{};
  ElevationMapData map_;  // the ground seen (perception)
  bool perceiving() const { return params_.mode == ControllerMode::ClosedLoop && params_.perception.enabled; }
  locomotion::LocomotionOutput loco_;
  std::array<LegCommandInput, model::kNumLegs> commands_;
  MeasuredLegs measured_;  // this tick's, shared by the detector, the estimator and the tip controller
  std::array<model::JointVector, model::kNumLegs> qd_;
  void updateContactsAndEstimate(const plant::PlantState& state);
  BodyWrench bodyFeedback() const;             // none in paper mode
};

}  // namespace leggo::control
