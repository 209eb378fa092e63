#pragma once
// The loop that runs a robot in real time (`leggo serve`, or a team's own
// program: examples/serve_robot): its controller behind the robot state
// machine, twists from cmd_vel through the command guard, its state out on
// DDS (serve_publisher.hpp), against a plant that paces it (serve_plant.hpp).
//
// A lifecycle like ros2_control's controllers':
//   configure(setup, settings)  the controller, the state machine and the
//                               command guard, from the robot's files
//   activate(plant)             the DDS interface comes up; the robot is
//                               asked to stand
//   update()                    one tick: wait for the plant's state, take
//                               the newest command, control, apply, publish
//   deactivate()                the DDS interface goes; the summary is kept
// ros2_control's update(time, period) is given both by its manager; here the
// plant paces the loop and the period is the controller's, so update() reads
// the monotonic clock itself once the plant's state is in (the command
// watchdog and the diagnostics' schedule run on it: a lost link is a
// wall-clock fact, and a loop that falls behind must not stretch a timeout).

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "leggo/config/robot_setup.hpp"
#include "leggo/runtime/command_guard.hpp"
#include "leggo/runtime/dds_bridge.hpp"
#include "leggo/runtime/live_robot.hpp"
#include "leggo/runtime/serve_plant.hpp"
#include "leggo/runtime/serve_publisher.hpp"

namespace leggo::runtime {

struct ServeSettings {
  int domain = 0;               ///< DDS domain id
  bool localhost_only = true;   ///< DDS on 127.0.0.1 only
};

/// What one update() did.
struct TickReport {
  bool controlled = false;  ///< the plant answered and got a command
  bool fell_silent = false; ///< the first tick of a silence
  bool resumed = false;     ///< the first state after a silence
  bool estopped = false;    ///< this tick stopped the robot (its plant fell silent)
};

/// What serve says at the end: deactivate() keeps it.
/// What became of the goals and plans that arrived (rt/goal_pose, rt/plan).
struct PathCounters {
  std::uint64_t accepted = 0;     ///< handed to the path follower
  std::uint64_t refused = 0;      ///< the follower refused it (control::PathError: too few or many points, NaN, ...)
  std::uint64_t wrong_frame = 0;  ///< in a frame other than map (or none)
  std::uint64_t cancelled = 0;    ///< a path followed, cancelled by a cmd_vel that asked to move
};

struct ServeSummary {
  BridgeCounters bridge;
  PathCounters paths;
  CommandCounters guard;
  double plant_time = 0.0;  ///< s, the plant's last
  std::vector<double> command_age_us;
};

class ServeLoop {
 public:
  ServeLoop() = default;
  ServeLoop(const ServeLoop&) = delete;
  ServeLoop& operator=(const ServeLoop&) = delete;
  ~ServeLoop();

  /// Builds the controller and its state machine (throws config::ConfigError).
  void configure(config::RobotSetup setup, const ServeSettings& settings);
  /// Brings up the DDS interface on `plant`, which must outlive the loop's activity.
  void activate(ServePlant& plant);
  /// One tick; a report of nothing done while not active. The controller's
  /// tick in it allocates nothing; the DDS messages published may.
  TickReport update();
  ServeSummary deactivate();

  bool configured() const { return live_ != nullptr; }
  bool active() const { return plant_ != nullptr; }
  const LiveRobot& robot() const { return *live_; }
  double plantTime() const { return plant_time_; }
  /// What became of the goals and plans that arrived so far.
  const PathCounters& paths() const { return paths_; }
  /// Whether the robot is e-stopped (a silent plant, or its own limits).
  bool stopped() const { return live_ && live_->machine().state() == RobotState::EStop; }
  /// The summary on stdout, its first line headed `program` (the plant's own part included).
  void printSummary(const ServeSummary& summary, const ServePlant& plant, const char* program = "leggo serve") const;

 private:
  double sinceActivation() const;

  ServeSettings settings_;
  std::unique_ptr<LiveRobot> live_;
  std::optional<CommandGuard> guard_;
  std::unique_ptr<DdsBridge> bridge_;
  std::unique_ptr<ServePublisher> publisher_;
  ServePlant* plant_ = nullptr;
  std::chrono::steady_clock::time_point started_;
  long state_every_ = 1;  // ticks per state publication (50 Hz)
  long tick_ = 0;
  double plant_time_ = 0.0;
  double last_state_wall_ = 0.0;  // s on the monotonic clock when the plant's last state came
  bool silent_ = false;
  PlantTruth truth_;
  ros::PoseWithCovarianceStamped pose_in_;  // reused: its frame_id's storage is kept from tick to tick
  ros::PoseStamped goal_in_;                // likewise
  ros::Path plan_in_;                       // swapped with the bridge's (takePathRequest)
  std::vector<control::Waypoint> waypoints_;  // reserved to the follower's capacity
  PathCounters paths_;
  void takePathRequest();
  std::vector<double> command_age_us_;
};

}  // namespace leggo::runtime
