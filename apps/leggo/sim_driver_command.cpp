// `leggo sim-driver SCENARIO [--link NAME] [--duration S] [--seed N]`: the
// scenario's simulated Bruce as an external drive driver — what a robot's
// EtherCAT or CAN driver is to `leggo serve --plant shm` — over iceoryx
// shared memory (docs/guide/hardware-driver.md). It steps in real time, one
// control period at a time, as a bus cycle would:
//   publish the joints' and IMU's state k; wait up to half a period for the
//   command that answers k (else keep the newest it has: counted late);
//   step the physics with it; sleep to the next period.
// The plant profile's latency (one bus cycle each way) is simulated inside,
// as in-process runs have it, so a controller that answers in time sees the
// same plant either way. The drive-side watchdog (hardware/drive_watchdog.hpp,
// the profile's `drive_watchdog`): no command for its timeout → the joints
// are damped; so is a command that asks for it (the controller's e-stop).
// At the end: the round trip from a state to the command answering it,
// the period jitter, and the link's counts.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "simulated_robot.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/diagnostics/percentile.hpp"
#include "leggo/hardware/drive_watchdog.hpp"
#include "leggo/hardware/plant_wire.hpp"
#include "leggo/hardware/shm_link.hpp"
#include "leggo/runtime/periodic_loop.hpp"
#include "leggo/runtime/realtime.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::app {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onDriverSignal(int) { g_stop.store(true); }

struct SimDriverOptions {
  std::string scenario;
  std::string link = hardware::defaultLinkName();
  double duration = 0.0;  // 0: until Ctrl-C
  std::optional<std::uint64_t> seed;
};

struct DriverRecord {
  std::vector<double> round_trip_us;  // state published → its answer arrived
  std::uint64_t periods = 0, answered = 0, late = 0, damped_periods = 0;
};

void printDriverSummary(const DriverRecord& r, const runtime::PeriodicLoop& loop, const hardware::DriverLink& link,
                        const hardware::DriveWatchdog& watchdog, double sim_time, double period) {
  const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  using diagnostics::percentile;
  std::printf("leggo sim-driver: %.1f s simulated, %llu periods of %.0f us\n", sim_time, u(r.periods), 1e6 * period);
  const runtime::LoopStatistics s = loop.statistics();
  std::printf("  loop: jitter p50 %.1f us, p99 %.1f us, max %.1f us, %llu overruns skipping %llu periods\n",
              s.jitter_p50_us, s.jitter_p99_us, s.jitter_max_us, u(s.overruns), u(s.skipped_periods));
  if (!r.round_trip_us.empty()) {
    std::printf("  round trip, state sent -> the command answering it received: p50 %.1f us, p99 %.1f us, "
                "p99.9 %.1f us, max %.1f us over %zu answers\n",
                percentile(r.round_trip_us, 0.5), percentile(r.round_trip_us, 0.99),
                percentile(r.round_trip_us, 0.999), percentile(r.round_trip_us, 1.0), r.round_trip_us.size());
  }
  std::printf("  answered within half a period: %llu of %llu states; %llu late while the controller was there "
              "(the newest older command used)\n",
              u(r.answered), u(r.periods), u(r.late));
  const hardware::LinkCounters c = link.counters();
  std::printf("  link: %llu states sent (%llu not sent: no free chunk), %llu commands received (%llu lost in "
              "sequence gaps, %llu superseded, %llu wrong version, %llu controller restarts)\n",
              u(c.sent), u(c.loan_failures), u(c.received), u(c.lost), u(c.superseded), u(c.wrong_version),
              u(c.restarts));
  std::printf("  drive watchdog (timeout %.1f ms): %llu periods damped, %llu trips", 1e3 * watchdog.timeout(),
              u(r.damped_periods), u(watchdog.trips()));
  if (watchdog.trips() > 0)
    std::printf("; the last damped the joints %.2f ms after the last command", 1e3 * watchdog.lastTripSilence());
  std::printf("\n");
}

// The last command received (a copy: the link's is lent until the next take).
struct CommandInHand {
  hardware::CommandMessage newest;
  bool have = false;
};

// Waits up to half a period for the command answering state `sent` (0: none
// was sent), taking every command that arrives meanwhile. Whether it came.
bool awaitAnswer(hardware::DriverLink& link, std::uint64_t sent, std::int64_t period_ns, double sim_time,
                 CommandInHand& in_hand, hardware::DriveWatchdog& watchdog, DriverRecord& record) {
  const std::int64_t sent_ns = hardware::monotonicNanoseconds();
  const std::int64_t deadline = sent_ns + period_ns / 2;
  bool answered = false;
  for (std::int64_t now = sent_ns; !answered && now < deadline; now = hardware::monotonicNanoseconds()) {
    const hardware::CommandMessage* c = link.waitCommand(1e-9 * static_cast<double>(deadline - now));
    if (c == nullptr) continue;
    const std::int64_t at = hardware::monotonicNanoseconds();
    if (!in_hand.have) {
      std::printf("leggo sim-driver: controller connected at %.2f s\n", sim_time);
      std::fflush(stdout);
    }
    in_hand.newest = *c;
    in_hand.have = true;
    watchdog.commanded(at);
    if (sent != 0 && c->answers == sent) {
      answered = true;
      if (record.round_trip_us.size() < record.round_trip_us.capacity())
        record.round_trip_us.push_back(1e-3 * static_cast<double>(at - sent_ns));
    }
  }
  return answered;
}

int simDriver(const SimDriverOptions& o) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed reader must not kill the plant's loop
  experiment::Scenario scenario = experiment::loadScenario(inputFile(o.scenario));
  if (o.seed) scenario.seed = *o.seed;
  const experiment::ScenarioSetup setup = experiment::loadScenarioSetup(scenario);
  auto sim = seatedSimulator(scenario, setup);  // where `leggo serve`'s state machine starts
  hardware::joinSharedMemory("leggo-sim-driver");  // a LinkError (no RouDi, a taken link) is exit 4, in main
  auto link = std::make_unique<hardware::DriverLink>(o.link);
  const runtime::RealTimeStatus rt = runtime::enableRealTime();
  if (!rt.message.empty()) std::cerr << "leggo sim-driver: " << rt.message << "\n";

  const double period = 1.0 / setup.sim.control_rate;
  const std::int64_t period_ns = std::llround(period * 1e9);
  const long ticks = o.duration > 0 ? std::lround(o.duration / period) : -1;
  const std::size_t expected = ticks > 0 ? static_cast<std::size_t>(ticks) : 800 * 3600;
  const sim::PlantProfile& profile = setup.sim.plant;
  hardware::DriveWatchdog watchdog(profile.drive_command_timeout, profile.drive_damping);
  std::printf("leggo sim-driver: %s on %s, plant %s (seed %llu), link '%s' (iceoryx), %.0f Hz; drives damp after "
              "%.1f ms without a command\n",
              scenario.name.c_str(), scenario.terrain.type.c_str(), profile.name.c_str(),
              static_cast<unsigned long long>(setup.sim.seed), o.link.c_str(), setup.sim.control_rate,
              1e3 * watchdog.timeout());
  std::fflush(stdout);

  DriverRecord record;
  record.round_trip_us.reserve(expected);
  // A bus cycle that overran runs at once: a skipped period would read as a silent driver.
  runtime::PeriodicLoop loop(period, expected, runtime::OverrunPolicy::RunLate);
  CommandInHand in_hand;
  plant::JointCommand command;
  std::signal(SIGINT, onDriverSignal);
  std::signal(SIGTERM, onDriverSignal);
  for (long k = 0; (ticks < 0 || k < ticks) && !g_stop.load(); ++k) {
    const plant::PlantState& sensed = sim->sense();
    std::uint64_t sent = 0;
    if (hardware::StateMessage* m = link->loanState()) {
      hardware::toWire(sensed, *m);
      m->stamp_ns = 0;  // stamped as it is published
      sent = link->publishState();
    }
    const bool answered = awaitAnswer(*link, sent, period_ns, sensed.time, in_hand, watchdog, record);
    ++record.periods;
    const std::uint64_t trips_before = watchdog.trips();
    const bool silent = watchdog.mustDamp(hardware::monotonicNanoseconds());
    if (answered) {
      ++record.answered;
    } else if (!silent) {
      ++record.late;  // a controller that is there but did not answer this state in time
    }
    const bool damp = silent || (in_hand.have && in_hand.newest.mode == hardware::CommandMode::Damp);
    if (watchdog.trips() != trips_before) {
      std::printf("leggo sim-driver: controller silent at %.2f s: drives damping, %.3f ms after the last command "
                  "(the check before: %.3f ms)\n",
                  sensed.time, 1e3 * watchdog.lastTripSilence(), 1e3 * watchdog.checkBeforeLastTripSilence());
      std::fflush(stdout);
    }
    if (damp) {
      ++record.damped_periods;
      watchdog.damp(sensed.qd.data(), command.tau.data(), plant::kNumJoints);
    } else {
      hardware::fromWire(in_hand.newest, command);
    }
    sim->step(command);
    loop.wait();
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  printDriverSummary(record, loop, *link, watchdog, sim->time(), period);
  hardware::closeLinkWithin(hardware::kLinkCloseGrace, kExitOk, "leggo sim-driver", [&] { link.reset(); });
  return kExitOk;
}

}  // namespace

Runner addSimDriverCommand(CLI::App& app) {
  auto o = std::make_shared<SimDriverOptions>();
  CLI::App* cmd = app.add_subcommand("sim-driver", "the simulator as an external drive driver over shared memory "
                                                   "(for leggo serve --plant shm)");
  cmd->add_option("scenario", o->scenario, "scenario YAML (robot, terrain, plant, faults)")->required();
  cmd->add_option("--link", o->link, "the link's name (as serve's --link)")->capture_default_str();
  cmd->add_option("--duration", o->duration, "seconds to run (default: until Ctrl-C)")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--seed", o->seed, "random seed, overriding the scenario's")->check(wholeUpTo(experiment::kMaxSeed));
  return [o]() { return simDriver(*o); };
}

}  // namespace leggo::app
