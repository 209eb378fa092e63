// `leggo serve [--sim SCENARIO] [--plant sim|shm] [--robot R --controller C --gaits G --gait NAME] ...`:
// a robot's controller in real time behind the ROS 2 compatible DDS
// interface (runtime/serve_loop.hpp), on a scenario's simulator in this
// process (`--plant sim`, the default) or on a driver process over shared
// memory (`--plant shm`: `leggo sim-driver`, or a robot's drives). With
// --plant shm no scenario is needed: the robot, controller and gait files
// (the shipped Bruce's by default) are all the serve loop takes, and that
// path uses no simulator code. It stands up, walks the twists that arrive
// on cmd_vel (guarded: NaN and anything beyond 10x the limits rejected,
// excess clamped, 0.5 s watchdog) and publishes odom and joint_states at
// 50 Hz, imu at 100 Hz and the legs' health on diagnostics (1 Hz, and at
// once when it changes). A scenario's `faults` are injected at their times.
// At the end it prints the loop's period jitter and the age of commands when
// the tick used them.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "mode_option.hpp"
#include "simulated_robot.hpp"
#include "leggo/config/robot_setup.hpp"
#include "leggo/experiment/run_recorder.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/hardware/shm_link.hpp"
#include "leggo/runtime/realtime.hpp"
#include "leggo/runtime/serve_loop.hpp"
#include "leggo/runtime/shm_plant.hpp"

namespace leggo::app {
namespace {


std::atomic<bool> g_stop{false};
extern "C" void onServeSignal(int) { g_stop.store(true); }

struct ServeOptions {
  std::string scenario;  // empty: --plant shm with the robot files below
  std::string robot = "config/robots/bruce.yaml";
  std::string controller = "config/controller.yaml";
  std::string gaits = "config/gaits.yaml";
  std::string gait = "tripod";
  double duration = 0.0;  // 0: until Ctrl-C
  int domain = 0;
  bool localhost = true;
  std::string mode;  // empty: the scenario's or controller file's
  std::string plant = "sim";  // sim: in this process; shm: a driver over shared memory
  std::string link = hardware::defaultLinkName();
  double driver_wait = 10.0;  // s for the driver's first state
  int driver_timeout = 0;     // periods; 0: the controller file's runtime.driver_timeout_periods
};

// The robot the serve loop runs without a scenario: the files named on the
// command line (the shipped Bruce's by default).
config::RobotSetup robotSetup(const ServeOptions& o) {
  config::RobotFiles files{inputFile(o.robot), inputFile(o.controller), inputFile(o.gaits), o.gait, 0.0,
                           std::nullopt, std::nullopt, "", {}};
  if (!o.mode.empty()) files.mode = control::controllerModeNamed(o.mode);
  return config::loadRobotSetup(files);
}

// Tells what update() reported, as it happens: the first few silences (a
// machine without a real-time kernel may stall often; the summary counts
// them all), the e-stop, the plant's return.
class SilenceNotices {
 public:
  void tell(const runtime::TickReport& r, const runtime::ServePlant& plant, double plant_time) {
    if (r.fell_silent && ++told_ <= kTold)
      std::fprintf(stderr, "leggo serve: no state from the plant after %.3f s of plant time: %s%s\n", plant_time,
                   plant.silence(), told_ == kTold ? " (further silences are counted, not printed)" : "");
    if (r.estopped) std::fprintf(stderr, "leggo serve: e-stop: %s\n", plant.silence());
    if (r.resumed && told_ <= kTold)
      std::fprintf(stderr, "leggo serve: plant back at %.3f s of plant time\n", plant_time);
  }

 private:
  static constexpr int kTold = 10;
  int told_ = 0;
};

// The limits a cmd_vel meets, said once at start: the clamp of the
// controller file's runtime section, and what the gait can walk (the
// command limiter cuts between the two when the clamp is the higher).
void sayCommandLimits(const runtime::LiveRobot& robot) {
  const config::RobotSetup& setup = robot.setup();
  const locomotion::LocomotionModel& model = robot.controller().locomotionModel();
  const int gait = model.gaitIndex(setup.gait);
  if (gait < 0) return;
  const auto top = model.walkableTopSpeed(gait, setup.params.locomotion.step_frequency);
  const runtime::CommandLimits& clamp = setup.runtime.command;
  std::printf("leggo serve: cmd_vel is clamped to %.3f m/s and %.3f rad/s (runtime.max_linear_speed, "
              "runtime.max_yaw_rate); %s%s\n",
              clamp.max_linear, clamp.max_angular, experiment::walkableText(setup.gait, top).c_str(),
              clamp.max_linear > 1.001 * top.speed ? ", so the command limiter cuts faster twists the clamp lets through"
                                                   : "");
}

int serve(const ServeOptions& o) {
  // A reader that has gone (`leggo serve | head`, a closed terminal) must not
  // kill the robot's loop: writes to it fail quietly instead. First thing, so
  // that even the banner cannot.
  std::signal(SIGPIPE, SIG_IGN);
  const bool shm = o.plant == "shm";
  if (!shm && o.scenario.empty()) {
    std::fprintf(stderr, "leggo serve: --plant sim needs a scenario: --sim SCENARIO (or --plant shm)\n");
    return kExitBadInput;
  }
  std::optional<experiment::Scenario> scenario;
  if (!o.scenario.empty()) {
    scenario = experiment::loadScenario(inputFile(o.scenario));
    applyMode(o.mode, *scenario);
  }
  std::optional<experiment::ScenarioSetup> sim_setup;
  if (scenario) sim_setup = experiment::loadScenarioSetup(*scenario);
  runtime::ServeLoop loop;
  loop.configure(sim_setup ? config::RobotSetup(*sim_setup) : robotSetup(o), {o.domain, o.localhost});
  const double period = loop.robot().period();
  const long ticks = o.duration > 0 ? std::lround(o.duration / period) : -1;
  const std::size_t expected_ticks = ticks > 0 ? static_cast<std::size_t>(ticks) : 800 * 3600;
  const std::string robot_name = scenario ? scenario->name : loop.robot().robot().name;
  std::unique_ptr<runtime::ServePlant> plant;
  if (shm) {
    std::printf("leggo serve: waiting up to %.0f s for a driver on link '%s' (iceoryx shared memory)\n",
                o.driver_wait, o.link.c_str());
    std::fflush(stdout);
    const int timeout = o.driver_timeout > 0 ? o.driver_timeout : loop.robot().runtimeSettings().driver_timeout_periods;
    plant = std::make_unique<runtime::ShmPlant>(o.link, period, timeout, o.driver_wait, expected_ticks);
  } else {
    plant = std::make_unique<SimulatedPlant>(seatedSimulator(*scenario, *sim_setup), period,
                                             expected_ticks);
  }
  loop.activate(*plant);
  const runtime::RealTimeStatus rt = runtime::enableRealTime();
  if (!rt.message.empty()) std::cerr << "leggo serve: " << rt.message << "\n";
  const std::string on = shm ? "a driver on link '" + o.link + "'" : scenario->terrain.type;
  std::printf("leggo serve: %s on %s, %s controller, DDS domain %d%s; cmd_vel in; odom, joint_states, imu, tf, clock, diagnostics and (latched) tf_static, robot_description out\n",
              robot_name.c_str(), on.c_str(), control::toString(loop.robot().mode()), o.domain,
              o.localhost ? " (localhost only)" : "");
  sayCommandLimits(loop.robot());
  std::fflush(stdout);
  std::signal(SIGINT, onServeSignal);
  std::signal(SIGTERM, onServeSignal);
  SilenceNotices notices;
  for (long k = 0; (ticks < 0 || k < ticks) && !g_stop.load(); ++k)
    notices.tell(loop.update(), *plant, loop.plantTime());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const runtime::ServeSummary summary = loop.deactivate();
  loop.printSummary(summary, *plant);
  const bool stopped = loop.stopped();
  if (stopped) std::fprintf(stderr, "leggo serve: safe stop: %s\n", loop.robot().machine().stopReason());
  const int code = stopped ? kExitFell : kExitOk;
  plant->release(code);
  return code;
}

}  // namespace

Runner addServeCommand(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "Bruce's controller in real time behind the DDS interface, on the simulator or a driver");
  CLI::Option* sim = cmd->add_option("--sim", o->scenario,
                                     "scenario YAML: its robot, controller, gait and (--plant sim) terrain and "
                                     "plant; required with --plant sim");
  // The robot's own files, for a plant that is not a scenario's: a scenario names its own.
  cmd->add_option("--robot", o->robot, "without --sim: the robot description")->capture_default_str()->excludes(sim);
  cmd->add_option("--controller", o->controller, "without --sim: the controller file (its runtime section too)")
      ->capture_default_str()
      ->excludes(sim);
  cmd->add_option("--gaits", o->gaits, "without --sim: the gait table")->capture_default_str()->excludes(sim);
  cmd->add_option("--gait", o->gait, "without --sim: the gait it walks (at the controller file's step frequency)")
      ->capture_default_str()
      ->excludes(sim);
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
  cmd->add_option("--domain", o->domain, "DDS domain id (default: ROS_DOMAIN_ID, as ROS 2 reads it; else 0)")
      ->envname("ROS_DOMAIN_ID")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  cmd->add_flag("!--no-localhost", o->localhost, "allow DDS beyond 127.0.0.1 (default: localhost only)");
  addModeOption(cmd, o->mode);
  return [o]() { return serve(*o); };
}

}  // namespace leggo::app
