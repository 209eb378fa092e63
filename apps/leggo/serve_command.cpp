// `leggo serve --sim SCENARIO [--plant sim|shm] [--link NAME] [--duration S] [--domain N] [--no-localhost]`:
// Bruce's controller in real time behind the ROS 2 compatible DDS interface,
// on the scenario's simulator in this process (`--plant sim`, the default) or
// on a driver process over shared memory (`--plant shm`: `leggo sim-driver`,
// or a robot's drives; serve_plant.hpp). One loop for both.
// It stands up, walks the twists that arrive on cmd_vel (guarded: NaN and
// anything beyond 10x the limits rejected, excess clamped, 0.5 s watchdog) and publishes odom and
// joint_states at 50 Hz, imu at 100 Hz and the legs' health on diagnostics
// (1 Hz, and at once when it changes). A scenario's `faults` are injected
// at their times. At the end it prints the loop's
// period jitter and the age of commands when the tick used them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "mode_option.hpp"
#include "live_robot.hpp"
#include "serve_plant.hpp"
#include "shm_plant.hpp"
#include "leggo/hardware/shm_link.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/diagnostics/percentile.hpp"
#include "leggo/runtime/command_guard.hpp"
#include "leggo/runtime/dds_bridge.hpp"
#include "leggo/runtime/health_diagnostics.hpp"
#include "leggo/runtime/periodic_loop.hpp"
#include "leggo/runtime/realtime.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/sim/model_builder.hpp"

namespace leggo::app {
namespace {

namespace ros = runtime::ros;

std::atomic<bool> g_stop{false};
extern "C" void onServeSignal(int) { g_stop.store(true); }

struct ServeOptions {
  std::string scenario;
  double duration = 0.0;  // 0: until Ctrl-C
  int domain = 0;
  bool localhost = true;
  std::string mode;  // empty: the scenario's or controller file's
  std::string plant = "sim";  // sim: in this process; shm: a driver over shared memory
  std::string link = hardware::defaultLinkName();
  double driver_wait = 10.0;  // s for the driver's first state
  int driver_timeout = 0;     // periods; 0: the controller file's runtime.driver_timeout_periods
};

// What rt/diagnostics reports: the controller's leg health and the state
// machine's state; stale sensors while the plant has been silent `silent_for` s.
runtime::HealthSnapshot healthOf(const LiveRobot& live, double time, double silent_for = -1.0) {
  const control::Controller& c = live.controller();
  return {&c.health(), c.parkedLeg(),       live.machine().state(), live.machine().stopReason(),
          time,        live.robot().name, silent_for};
}

// Seconds on the monotonic clock since `start`.
double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The robot's outputs, as ROS messages: odometry (the controller's state
// estimate on rt/odom; where the plant is the simulator in this process, its
// truth on rt/ground_truth/odom — a driver has none), the
// odom → base_link transform, joint states and the simulated clock at 50 Hz,
// each new IMU sample as it arrives; once, latched: the URDF and the fixed
// frames (imu, the leg tips), so that rviz draws the robot with
// robot_state_publisher's help or a URDF display alone.
class ServePublisher {
 public:
  ServePublisher(runtime::DdsBridge& bridge, const model::RobotModel& robot) : bridge_(bridge) {
    for (int i = 0; i < model::kNumLegs; ++i)
      for (int k = 0; k < 3; ++k) joints_.name.push_back(sim::urdfJointName(i, k));  // as the URDF names them
    joints_.position.resize(18);
    joints_.velocity.resize(18);
    joints_.effort.resize(18);
    bridge_.publishRobotDescription(sim::buildUrdf(robot));
    ros::TFMessage fixed;
    auto add = [&](const std::string& parent, const std::string& child, const Eigen::Vector3d& at) {
      ros::TransformStamped t;
      t.header.frame_id = parent;
      t.child_frame_id = child;
      t.translation = {at.x(), at.y(), at.z()};
      fixed.transforms.push_back(t);
    };
    add("base_link", "imu", robot.body.com);  // as the URDF's imu_fixed joint
    for (int i = 0; i < model::kNumLegs; ++i) {
      const std::string leg(model::kLegNames[static_cast<std::size_t>(i)]);
      add(sim::jointName(i, 2), leg + "_tip", Eigen::Vector3d(robot.legs[static_cast<std::size_t>(i)].links.tibia, 0, 0));
    }
    bridge_.publishStatic(fixed);
    odom_tf_.transforms.resize(1);
    odom_tf_.transforms[0].header.frame_id = "odom";
    odom_tf_.transforms[0].child_frame_id = "base_link";
  }

  // Stamps are the plant's time (the simulator's, or the driver's clock since it started).
  void publishState(const LiveRobot& live, const plant::PlantState& sensed, double wall_now) {
    const control::BodyEstimate& e = live.estimate();
    const ros::Time stamp = ros::Time::fromSeconds(sensed.time);
    bridge_.publish(ros::Clock{stamp});  // the stamps below are simulated time
    bridge_.publish(odometry(stamp, e.position, e.orientation, e.velocity, e.angular_velocity));
    ros::TransformStamped& t = odom_tf_.transforms[0];
    t.header.stamp = stamp;
    t.translation = {e.position.x(), e.position.y(), e.position.z()};
    t.rotation = {e.orientation.x(), e.orientation.y(), e.orientation.z(), e.orientation.w()};
    bridge_.publish(odom_tf_);
    if (const sim::Simulator* sim = live.simulator()) {
      const sim::GroundTruth g = sim->truth();
      bridge_.publishGroundTruth(odometry(stamp, g.position, g.orientation, g.linear_velocity, g.angular_velocity));
    }
    joints_.header.stamp = stamp;
    for (int j = 0; j < 18; ++j) {
      joints_.position[static_cast<std::size_t>(j)] = sensed.q[j];
      joints_.velocity[static_cast<std::size_t>(j)] = sensed.qd[j];
      joints_.effort[static_cast<std::size_t>(j)] = sensed.tau[j];
    }
    bridge_.publish(joints_);
    publishHealthIfDue(live, sensed.time, wall_now);
  }

  // rt/diagnostics at 1 Hz of the monotonic clock (`wall_now`, s), and at
  // once on any change; stamped with the plant's last time. While the plant
  // is silent its time stands still, so the schedule must not follow it (it
  // did: one ERROR, then nothing).
  void publishHealthIfDue(const LiveRobot& live, double plant_time, double wall_now, double silent_for = -1.0) {
    const runtime::HealthSnapshot snap = healthOf(live, plant_time, silent_for);
    if (!schedule_.due(wall_now, runtime::healthSignature(snap))) return;
    bridge_.publish(runtime::healthDiagnostics(snap));
  }

  void publishImuIfNew(const plant::PlantState& sensed) {
    if (sensed.imu.stamp == last_imu_) return;
    last_imu_ = sensed.imu.stamp;
    ros::Imu imu;
    imu.header.stamp = ros::Time::fromSeconds(sensed.imu.stamp);
    imu.header.frame_id = "imu";
    const auto& q = sensed.imu.orientation;
    imu.orientation = {q.x(), q.y(), q.z(), q.w()};
    const auto& w = sensed.imu.angular_velocity;
    const auto& a = sensed.imu.linear_acceleration;
    imu.angular_velocity = {w.x(), w.y(), w.z()};
    imu.linear_acceleration = {a.x(), a.y(), a.z()};
    bridge_.publish(imu);
  }

 private:
  // ROS: pose in the odom frame, twist in the child (body) frame.
  static ros::Odometry odometry(const ros::Time& stamp, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                const Eigen::Vector3d& world_velocity, const Eigen::Vector3d& body_rate) {
    ros::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.position = {p.x(), p.y(), p.z()};
    odom.orientation = {q.x(), q.y(), q.z(), q.w()};
    const Eigen::Vector3d v = q.inverse() * world_velocity;
    odom.twist.linear = {v.x(), v.y(), v.z()};
    odom.twist.angular = {body_rate.x(), body_rate.y(), body_rate.z()};
    return odom;
  }

  runtime::DdsBridge& bridge_;
  ros::JointState joints_;
  ros::TFMessage odom_tf_;
  double last_imu_ = -1.0;
  runtime::DiagnosticsSchedule schedule_{1.0};
};

void printServeSummary(const LiveRobot& live, const ServePlant& plant, double time, const runtime::DdsBridge& bridge,
                       const runtime::CommandGuard& guard, const std::vector<double>& command_age_us) {
  const auto& c = guard.counters();
  if (const sim::Simulator* sim = live.simulator()) {
    const auto g = sim->truth();
    std::printf("leggo serve: %.1f s served, state %s, body at x %.2f m y %.2f m\n", time,
                runtime::toString(live.machine().state()), g.position.x(), g.position.y());
  } else {
    const Eigen::Vector3d& p = live.estimate().position;
    std::printf("leggo serve: %.1f s served, state %s, body at x %.2f m y %.2f m (the state estimate)\n", time,
                runtime::toString(live.machine().state()), p.x(), p.y());
  }
  const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  plant.printSummary();
  const runtime::BridgeCounters b = bridge.counters();
  std::printf("  cmd_vel: %llu samples received: %llu used, %llu malformed, %llu NaN/inf, %llu beyond %.0fx the "
              "limits, %llu from another writer (%llu writers, %llu handovers)\n",
              u(b.received), u(b.accepted), u(b.malformed), u(b.invalid), u(b.absurd),
              runtime::kAbsurdCommandFactor, u(b.other_writer), u(b.writers), u(b.handovers));
  std::printf("  command guard: %llu accepted, %llu clamped, %llu watchdog stops\n", u(c.accepted), u(c.clamped),
              u(c.timeouts));
  for (const ros::DiagnosticStatus& d : runtime::healthDiagnostics(healthOf(live, time)).status)
    if (d.level != ros::DiagnosticStatus::kOk) std::printf("  %s: %s\n", d.name.c_str(), d.message.c_str());
  std::printf("  command age when the tick took it (its joint command reflects it that tick): p50 %.0f us, max %.0f us\n",
              diagnostics::percentile(command_age_us, 0.5), diagnostics::percentile(command_age_us, 1.0));
}

int serve(const ServeOptions& o) {
  // A reader that has gone (`leggo serve | head`, a closed terminal) must not
  // kill the robot's loop: writes to it fail quietly instead. First thing, so
  // that even the banner cannot.
  std::signal(SIGPIPE, SIG_IGN);
  experiment::Scenario scenario = experiment::loadScenario(inputFile(o.scenario));
  applyMode(o.mode, scenario);
  auto live = std::make_unique<LiveRobot>(scenario, o.plant == "shm" ? LiveRobot::Plant::External
                                                                     : LiveRobot::Plant::Simulated);
  const double period = live->period();
  const long ticks = o.duration > 0 ? std::lround(o.duration / period) : -1;
  const std::size_t expected_ticks = ticks > 0 ? static_cast<std::size_t>(ticks) : 800 * 3600;
  std::unique_ptr<ServePlant> plant;
  if (o.plant == "shm") {
    std::printf("leggo serve: waiting up to %.0f s for a driver on link '%s' (iceoryx shared memory)\n",
                o.driver_wait, o.link.c_str());
    std::fflush(stdout);
    const int timeout = o.driver_timeout > 0 ? o.driver_timeout : live->runtimeSettings().driver_timeout_periods;
    plant = std::make_unique<ShmPlant>(o.link, period, timeout, o.driver_wait, expected_ticks);
  } else {
    plant = std::make_unique<SimulatedPlant>(live->simulated(), period, expected_ticks);
  }
  auto bridge = std::make_unique<runtime::DdsBridge>(
      runtime::BridgeRole::Robot, runtime::DdsOptions{o.domain, o.localhost, live->runtimeSettings().takeover_after,
                                                      live->runtimeSettings().command});
  runtime::CommandGuard guard(live->runtimeSettings().command);
  const runtime::RealTimeStatus rt = runtime::enableRealTime();
  if (!rt.message.empty()) std::cerr << "leggo serve: " << rt.message << "\n";
  const std::string on = o.plant == "shm" ? "a driver on link '" + o.link + "'" : scenario.terrain.type;
  std::printf("leggo serve: %s on %s, %s controller, DDS domain %d%s; cmd_vel in; odom, joint_states, imu, tf, clock, diagnostics and (latched) tf_static, robot_description out\n",
              scenario.name.c_str(), on.c_str(), control::toString(live->mode()), o.domain,
              o.localhost ? " (localhost only)" : "");
  std::fflush(stdout);

  std::vector<double> command_age_us;
  command_age_us.reserve(100000);
  ServePublisher publisher(*bridge, live->robot());
  std::signal(SIGINT, onServeSignal);
  std::signal(SIGTERM, onServeSignal);

  // The command watchdog runs on the monotonic clock, not simulated time: a
  // lost link is a wall-clock fact, and a loop that falls behind must not
  // stretch the timeout.
  const auto wall_start = std::chrono::steady_clock::now();
  const long state_every = std::max(1L, std::lround(1.0 / (50.0 * period)));  // 50 Hz
  double plant_time = 0.0;
  double last_state_wall = 0.0;  // s on the monotonic clock when the plant's last state came
  bool plant_silent = false;
  constexpr int kSilencesTold = 10;
  int silences_told = 0;
  for (long k = 0; (ticks < 0 || k < ticks) && !g_stop.load(); ++k) {
    const plant::PlantState* sensed = plant->next();  // waits for the tick
    if (sensed == nullptr) {
      // The plant fell silent: stop the robot (once; EStop holds until a
      // reset), and keep telling DDS so — the diagnostics say why.
      // Told as it happens, the first few times (a machine without a real-time
      // kernel may stall often); the summary counts them all.
      if (!plant_silent && ++silences_told <= kSilencesTold)
        std::fprintf(stderr, "leggo serve: no state from the plant after %.3f s of plant time: %s%s\n", plant_time,
                     plant->silence(),
                     silences_told == kSilencesTold ? " (further silences are counted, not printed)" : "");
      plant_silent = true;
      if (live->machine().state() != runtime::RobotState::EStop) {
        live->machine().estop(plant->silence());
        std::fprintf(stderr, "leggo serve: e-stop: %s\n", plant->silence());
      }
      const double wall = since(wall_start);
      publisher.publishHealthIfDue(*live, plant_time, wall, wall - last_state_wall);
      continue;
    }
    if (plant_silent && silences_told <= kSilencesTold)
      std::fprintf(stderr, "leggo serve: plant back at %.3f s of plant time\n", sensed->time);
    plant_silent = false;
    plant_time = sensed->time;
    const double now = since(wall_start);
    last_state_wall = now;
    ros::Twist incoming;
    double age = 0.0;
    if (bridge->takeCommand(incoming, &age)) {
      guard.submit({incoming.linear.x, incoming.linear.y, incoming.angular.z}, now);
      if (command_age_us.size() < command_age_us.capacity()) command_age_us.push_back(1e6 * age);
    }
    plant->apply(live->control(*sensed, guard.current(now)));
    if (k % state_every == 0) publisher.publishState(*live, *sensed, now);
    publisher.publishImuIfNew(*sensed);
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  printServeSummary(*live, *plant, plant_time, *bridge, guard, command_age_us);
  const bool stopped = live->machine().state() == runtime::RobotState::EStop;
  if (stopped) std::fprintf(stderr, "leggo serve: safe stop: %s\n", live->machine().stopReason());
  const int code = stopped ? kExitFell : kExitOk;
  plant->release(code);
  return code;
}

}  // namespace

Runner addServeCommand(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "Bruce's controller in real time behind the DDS interface, on the simulator or a driver");
  cmd->add_option("--sim", o->scenario, "scenario YAML (robot, controller, gait; with --plant sim also terrain and plant)")
      ->required();
  cmd->add_option("--plant", o->plant, "sim: the scenario's simulator in this process; shm: a driver process over "
                                       "iceoryx shared memory (leggo sim-driver, or a robot's)")
      ->check(CLI::IsMember({"sim", "shm"}))
      ->capture_default_str();
  cmd->add_option("--link", o->link, "with --plant shm: the link's name (as the driver's --link)")->capture_default_str();
  cmd->add_option("--driver-timeout", o->driver_timeout,
                  "with --plant shm: periods a driver's newest state may age before the robot e-stops (default: the "
                  "controller file's runtime.driver_timeout_periods, 2; a machine without a real-time kernel, a VM, "
                  "stalls for a few ms now and then: 8 there)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--driver-wait", o->driver_wait, "with --plant shm: seconds to wait for the driver's first state")
      ->check(finiteIn(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--duration", o->duration, "seconds to serve (default: until Ctrl-C)")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--domain", o->domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  cmd->add_flag("!--no-localhost", o->localhost, "allow DDS beyond 127.0.0.1 (default: localhost only)");
  addModeOption(cmd, o->mode);
  return [o]() { return serve(*o); };
}

}  // namespace leggo::app
