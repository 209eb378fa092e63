#include "leggo/runtime/serve_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "leggo/diagnostics/percentile.hpp"
#include "leggo/runtime/slam_pose_in.hpp"

namespace leggo::runtime {

ServeLoop::~ServeLoop() = default;

void ServeLoop::configure(config::RobotSetup setup, const ServeSettings& settings) {
  if (active()) throw std::logic_error("ServeLoop::configure while active");
  settings_ = settings;
  live_ = std::make_unique<LiveRobot>(std::move(setup));
  guard_.emplace(live_->runtimeSettings().command);
  state_every_ = std::max(1L, std::lround(1.0 / (50.0 * live_->period())));  // 50 Hz
  command_age_us_.clear();
  command_age_us_.reserve(100000);
  waypoints_.reserve(control::PathFollowerData::kCapacity);
  paths_ = {};
}

void ServeLoop::activate(ServePlant& plant) {
  if (!configured()) throw std::logic_error("ServeLoop::activate before configure");
  const config::RuntimeSettings& rs = live_->runtimeSettings();
  bridge_ = std::make_unique<DdsBridge>(
      BridgeRole::Robot, DdsOptions{settings_.domain, settings_.localhost_only, rs.takeover_after, rs.command});
  publisher_ = std::make_unique<ServePublisher>(*bridge_, live_->robot());
  plant_ = &plant;
  started_ = std::chrono::steady_clock::now();
  tick_ = 0;
  silent_ = false;
}

double ServeLoop::sinceActivation() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

TickReport ServeLoop::update() {
  TickReport report;
  if (plant_ == nullptr) return report;  // not active: nothing to tick
  const plant::PlantState* sensed = plant_->next();  // waits for the tick
  const double now = sinceActivation();
  const long k = tick_++;
  if (sensed == nullptr) {
    // The plant fell silent: stop the robot (once; EStop holds until a
    // reset), and keep telling DDS so — the diagnostics say why.
    report.fell_silent = !silent_;
    silent_ = true;
    if (live_->machine().state() != RobotState::EStop) {
      live_->machine().estop(plant_->silence());
      report.estopped = true;
    }
    publisher_->publishHealthIfDue(*live_, plant_time_, now, now - last_state_wall_);
    return report;
  }
  report.resumed = silent_;
  report.controlled = true;
  silent_ = false;
  plant_time_ = sensed->time;
  last_state_wall_ = now;
  ros::Twist incoming;
  double age = 0.0;
  if (bridge_->takeCommand(incoming, &age)) {
    // An operator who asks to move takes over from a path being followed.
    const bool moves = incoming.linear.x != 0.0 || incoming.linear.y != 0.0 || incoming.angular.z != 0.0;
    if (moves && live_->controller().path().active) {
      live_->clearPath();
      ++paths_.cancelled;
    }
    guard_->submit({incoming.linear.x, incoming.linear.y, incoming.angular.z}, now);
    if (command_age_us_.size() < command_age_us_.capacity()) command_age_us_.push_back(1e6 * age);
  }
  if (bridge_->takePose(pose_in_)) live_->correctPose(poseCorrectionFrom(pose_in_), sensed->time);
  takePathRequest();
  plant_->apply(live_->control(*sensed, guard_->current(now)));
  if (k % state_every_ == 0)
    publisher_->publishState(*live_, *sensed, plant_->truth(truth_) ? &truth_ : nullptr, now);
  publisher_->publishImuIfNew(*sensed);
  return report;
}

namespace {

// A waypoint at a pose, with the heading of its orientation (NaN for one
// that is not a unit quaternion, which the follower refuses) or none.
control::Waypoint waypointAt(const ros::PoseStamped& p, bool with_heading) {
  return {p.position.x, p.position.y, with_heading ? headingOfUnit(p.orientation) : 0.0, with_heading};
}

}  // namespace

// A goal is walked in a straight line from where the robot is in the map;
// a plan as given, facing along it, to its last pose's heading.
void ServeLoop::takePathRequest() {
  const PathRequest request = bridge_->takePathRequest(goal_in_, plan_in_);
  if (request == PathRequest::None) return;
  const std::string& frame = request == PathRequest::Goal ? goal_in_.header.frame_id : plan_in_.header.frame_id;
  if (!frame.empty() && frame != "map") {
    ++paths_.wrong_frame;
    return;
  }
  waypoints_.clear();
  if (request == PathRequest::Goal) {
    const control::BodyEstimate& here = live_->controller().mapEstimate();
    waypoints_.push_back({here.position.x(), here.position.y(), 0.0, false});
    waypoints_.push_back(waypointAt(goal_in_, true));
  } else {
    if (plan_in_.poses.size() > waypoints_.capacity()) {  // more than the follower holds
      ++paths_.refused;
      return;
    }
    for (std::size_t i = 0; i < plan_in_.poses.size(); ++i)
      waypoints_.push_back(waypointAt(plan_in_.poses[i], i + 1 == plan_in_.poses.size()));
  }
  const config::RuntimeSettings& rs = live_->runtimeSettings();
  const control::PathError error = live_->setPath(waypoints_, rs.path_speed, rs.goal_tolerance);
  ++(error == control::PathError::None ? paths_.accepted : paths_.refused);
}

ServeSummary ServeLoop::deactivate() {
  ServeSummary s;
  if (!active()) return s;
  s.bridge = bridge_->counters();
  s.guard = guard_->counters();
  s.paths = paths_;
  s.plant_time = plant_time_;
  s.command_age_us = command_age_us_;
  publisher_.reset();
  bridge_.reset();
  plant_ = nullptr;
  return s;
}

void ServeLoop::printSummary(const ServeSummary& s, const ServePlant& plant, const char* program) const {
  PlantTruth truth;
  const char* state = toString(live_->machine().state());
  if (plant.truth(truth)) {
    std::printf("%s: %.1f s served, state %s, body at x %.2f m y %.2f m\n", program, s.plant_time, state,
                truth.position.x(), truth.position.y());
  } else {
    const Eigen::Vector3d& p = live_->estimate().position;
    std::printf("%s: %.1f s served, state %s, body at x %.2f m y %.2f m (the state estimate)\n", program,
                s.plant_time, state, p.x(), p.y());
  }
  const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  plant.printSummary();
  const BridgeCounters& b = s.bridge;
  std::printf("  cmd_vel: %llu samples received: %llu used, %llu malformed, %llu NaN/inf, %llu beyond %.0fx the "
              "limits, %llu from another writer (%llu writers, %llu handovers)\n",
              u(b.received), u(b.accepted), u(b.malformed), u(b.invalid), u(b.absurd), kAbsurdCommandFactor,
              u(b.other_writer), u(b.writers), u(b.handovers));
  std::printf("  command guard: %llu accepted, %llu clamped, %llu watchdog stops\n", u(s.guard.accepted),
              u(s.guard.clamped), u(s.guard.timeouts));
  std::printf("  goal_pose and plan: %llu samples received, %llu malformed; %llu followed, %llu refused, %llu in a "
              "frame other than map, %llu cancelled by cmd_vel\n", u(b.path_received), u(b.path_malformed),
              u(s.paths.accepted), u(s.paths.refused), u(s.paths.wrong_frame), u(s.paths.cancelled));
  const auto& corrections = live_->controller().localizer().counts;
  const auto n = [&](control::CorrectionResult r) { return u(static_cast<std::uint64_t>(corrections[static_cast<std::size_t>(r)])); };
  using control::CorrectionResult;
  std::printf("  slam/pose: %llu samples received, %llu malformed; %llu fused, %llu ignored (localization off), "
              "refused: %llu not finite, %llu covariance not positive definite, %llu from the future, %llu too old, "
              "%llu jumps\n", u(b.slam_received), u(b.slam_malformed), n(CorrectionResult::Fused),
              n(CorrectionResult::Disabled), n(CorrectionResult::NotFinite), n(CorrectionResult::NotPositiveDefinite),
              n(CorrectionResult::FromTheFuture), n(CorrectionResult::TooOld), n(CorrectionResult::Jump));
  for (const ros::DiagnosticStatus& d : healthDiagnostics(healthOf(*live_, s.plant_time)).status)
    if (d.level != ros::DiagnosticStatus::kOk) std::printf("  %s: %s\n", d.name.c_str(), d.message.c_str());
  std::printf("  command age when the tick took it (its joint command reflects it that tick): p50 %.0f us, max %.0f us\n",
              diagnostics::percentile(s.command_age_us, 0.5), diagnostics::percentile(s.command_age_us, 1.0));
}

}  // namespace leggo::runtime
