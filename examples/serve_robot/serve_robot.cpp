// The program that would run a real robot with leggo, as a team would write
// one: the runtime's serve loop (leggo/runtime/serve_loop.hpp) on a drive
// driver over shared memory, configured from the robot's files alone — no
// scenario, no simulator. It links leggo's runtime, config, control and
// hardware libraries and nothing of the simulator (the test
// architecture.serve_without_simulator reads its symbols).
//
// Run: `iox-roudi &`, a driver (`leggo sim-driver SCENARIO --link L` or the
// robot's own, docs/guide/hardware-driver.md), then
//   leggo-serve-robot ROBOT.yaml CONTROLLER.yaml GAITS.yaml [--link L]
//                     [--duration S] [--domain N] [--driver-timeout PERIODS]
// and drive it over ROS 2's cmd_vel. Exit 0, 3 when the robot e-stopped,
// 2 for bad input, 4 when no driver answered.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/config/robot_setup.hpp"
#include "leggo/hardware/shm_link.hpp"
#include "leggo/runtime/serve_loop.hpp"
#include "leggo/runtime/shm_plant.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

struct Options {
  leggo::config::RobotFiles files;
  std::string link = leggo::hardware::defaultLinkName();
  double duration = 0.0;  // s; 0: until Ctrl-C
  int domain = 0;
  int driver_timeout = 0;  // periods; 0: the controller file's
};

int usage(const char* why) {
  std::fprintf(stderr,
               "leggo-serve-robot: %s\nusage: leggo-serve-robot ROBOT.yaml CONTROLLER.yaml GAITS.yaml [--link NAME] "
               "[--duration S] [--domain N] [--driver-timeout PERIODS]\n",
               why);
  return 2;
}

// A number in [lo, hi] from the command line, or false.
bool number(const char* text, double lo, double hi, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool parse(int argc, char** argv, Options& o, std::string& why) {
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    double v = 0.0;
    if (a == "--link" && has_value) {
      o.link = argv[++i];
    } else if (a == "--duration" && has_value && number(argv[i + 1], 0.0, 1e6, v)) {
      o.duration = v, ++i;
    } else if (a == "--domain" && has_value && number(argv[i + 1], 0, 232, v)) {
      o.domain = static_cast<int>(v), ++i;
    } else if (a == "--driver-timeout" && has_value && number(argv[i + 1], 1, 100, v)) {
      o.driver_timeout = static_cast<int>(v), ++i;
    } else if (a.rfind("--", 0) != 0 && positional < 3) {
      (positional == 0 ? o.files.robot : positional == 1 ? o.files.controller : o.files.gaits) = a;
      ++positional;
    } else {
      why = "cannot use '" + a + "' here (a value out of range, or an unknown option)";
      return false;
    }
  }
  if (positional != 3) why = "needs the robot, controller and gait files";
  return positional == 3;
}

int run(const Options& o) {
  leggo::runtime::ServeLoop loop;
  loop.configure(leggo::config::loadRobotSetup(o.files), {o.domain, true});
  const double period = loop.robot().period();
  const int timeout = o.driver_timeout > 0 ? o.driver_timeout : loop.robot().runtimeSettings().driver_timeout_periods;
  const long ticks = o.duration > 0 ? std::lround(o.duration / period) : -1;
  leggo::runtime::ShmPlant plant(o.link, period, timeout, 10.0, ticks > 0 ? static_cast<std::size_t>(ticks) : 800 * 60);
  loop.activate(plant);
  std::printf("leggo-serve-robot: %s on link '%s', DDS domain %d\n", loop.robot().robot().name.c_str(),
              o.link.c_str(), o.domain);
  std::fflush(stdout);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  for (long k = 0; (ticks < 0 || k < ticks) && !g_stop.load(); ++k) {
    const leggo::runtime::TickReport r = loop.update();
    if (r.estopped) std::fprintf(stderr, "leggo-serve-robot: e-stop: %s\n", plant.silence());
  }
  const leggo::runtime::ServeSummary summary = loop.deactivate();
  loop.printSummary(summary, plant, "leggo-serve-robot");
  const int code = loop.stopped() ? 3 : 0;
  plant.release(code);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string why;
  if (!parse(argc, argv, o, why)) return usage(why.c_str());
  try {
    return run(o);
  } catch (const leggo::config::ConfigError& e) {
    std::fprintf(stderr, "leggo-serve-robot: %s\n", e.what());
    return 2;
  } catch (const leggo::hardware::LinkError& e) {
    std::fprintf(stderr, "leggo-serve-robot: %s\n", e.what());
    return 4;
  }
}
