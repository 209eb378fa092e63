// `leggo bench sim [SCENARIO...]`: real-time factor and the share of time
// spent outside mj_step, medians over repeated runs.
// `leggo bench tick [--json] [--ticks N] [--turning]`: the cost of one full
// six-leg controller tick (Locomotion Engine + Tip Controller), timed tick by
// tick on a kinematic plant walking the tripod gait at 0.5 m/s, with the heap
// allocations made inside the ticks counted. With --turning the command
// changes direction every 100 ms (some of the new commands clamped), and the
// ticks that receive a new command are reported apart from the steady ones:
// medians of wall time, and the worst command-change tick's thread CPU time.
// Build type Release for numbers worth quoting.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "config_files.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/control/controller.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "leggo/diagnostics/percentile.hpp"
#include "leggo/runtime/realtime.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/sim/scenario_runner.hpp"
#include <filesystem>
#include <unistd.h>

namespace leggo::app {
namespace {

struct BenchOptions {
  bool json = false;
  bool realtime = true;
  bool turning = false;
  int ticks = 40000;
  ConfigFiles files;
};

int runTick(const BenchOptions& o) {
  Configuration loaded;
  try {
    loaded = loadConfiguration(o.files);
  } catch (const config::ConfigError& e) {
    std::cerr << "leggo bench: " << e.what() << "\n";
    return kExitBadInput;
  }
  const model::RobotModel& robot = loaded.robot;
  const config::ControllerConfig& params = loaded.controller;
  control::Controller controller(robot, params, loaded.gaits, "tripod");
  plant::PlantState state;
  state.q = controller.standingPosture();
  plant::JointCommand command;
  const trajectory::Twist twist{0.5, 0.0, 0.0};

  // The plant follows the commanded joints, so the controller sees a walk.
  auto step = [&]() {
    state.time += controller.period();
    controller.tick(state, twist, command);
    for (int i = 0; i < model::kNumLegs; ++i) {
      state.q.segment<3>(3 * i) = controller.tipController().leg(i).q_des;
      state.qd.segment<3>(3 * i) = controller.tipController().leg(i).qd_des;
    }
  };
  for (int k = 0; k < 2000; ++k) step();  // start-up and warm caches

  // As the control loop would run: locked memory, SCHED_FIFO (when allowed).
  runtime::RealTimeStatus rt;
  if (o.realtime) rt = runtime::enableRealTime();
  if (o.realtime && !rt.message.empty()) std::cerr << "leggo bench: " << rt.message << "\n";

  std::vector<double> micros, steady, changed;
  micros.reserve(static_cast<std::size_t>(o.ticks));
  steady.reserve(static_cast<std::size_t>(o.ticks));
  changed.reserve(static_cast<std::size_t>(o.ticks));
  std::size_t allocations = 0;
  double worst_change_cpu_us = 0.0;
  std::vector<double> change_cpu;
  int clamped_changes = 0;
  const int change_every = static_cast<int>(std::lround(0.1 * params.control_rate));  // 100 ms
  using Clock = std::chrono::steady_clock;
  trajectory::Twist current = twist;
  for (int k = 0; k < o.ticks; ++k) {
    const bool change = o.turning && k % change_every == 0;
    if (change) {
      // A new direction each time: heading steps by 67°, turn rate and
      // speed cycle, so that some commands are clamped.
      const double heading = 1.17 * (k / change_every);
      const double speed = 0.1 + 0.5 * std::fmod(0.37 * (k / change_every), 1.0);
      current = {speed * std::cos(heading), speed * std::sin(heading), 0.4 * std::sin(2.3 * heading)};
    }
    timespec c0{}, c1{};
    const std::size_t before = diagnostics::allocationCount();
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto t0 = Clock::now();
    state.time += controller.period();
    controller.tick(state, current, command);
    const auto t1 = Clock::now();
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    allocations += diagnostics::allocationCount() - before;
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    micros.push_back(us);
    (change ? changed : steady).push_back(us);
    if (change) {
      const double cpu = 1e6 * static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-3 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
      worst_change_cpu_us = std::max(worst_change_cpu_us, cpu);
      change_cpu.push_back(cpu);
      if (controller.locomotionOutput().limit.clamped()) ++clamped_changes;
    }
    for (int i = 0; i < model::kNumLegs; ++i) {
      state.q.segment<3>(3 * i) = controller.tipController().leg(i).q_des;
      state.qd.segment<3>(3 * i) = controller.tipController().leg(i).qd_des;
    }
  }
  std::sort(micros.begin(), micros.end());
  const double per_tick = static_cast<double>(allocations) / o.ticks;
  nlohmann::json out = {{"median_us", diagnostics::percentile(micros, 0.5)},
                        {"p99_us", diagnostics::percentile(micros, 0.99)},
                        {"p999_us", diagnostics::percentile(micros, 0.999)},
                        {"max_us", micros.back()},
                        {"allocations_per_tick", per_tick},
                        {"ticks", o.ticks},
                        {"budget_us", 1e6 / params.control_rate},
                        {"sched_fifo", rt.fifo},
                        {"memory_locked", rt.memory_locked},
                        {"turning", o.turning},
#ifdef NDEBUG
                        {"build", "release"}
#else
                        {"build", "debug"}
#endif
  };
  if (o.turning) {
    out["steady_median_us"] = diagnostics::percentile(steady, 0.5);
    out["change_median_us"] = diagnostics::percentile(changed, 0.5);
    out["change_ticks"] = changed.size();
    out["clamped_changes"] = clamped_changes;
    out["worst_change_cpu_us"] = worst_change_cpu_us;
    out["change_cpu_p99_us"] = diagnostics::percentile(change_cpu, 0.99);
  }
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("controller tick, six legs, tripod %s on a kinematic plant, %d ticks\n",
                o.turning ? "with a new direction every 100 ms" : "0.5 m/s", o.ticks);
    std::printf("  median %.2f us, p99 %.2f us, p99.9 %.2f us, max %.2f us (budget %.0f us at %.0f Hz)\n",
                out["median_us"].get<double>(), out["p99_us"].get<double>(), out["p999_us"].get<double>(),
                out["max_us"].get<double>(), out["budget_us"].get<double>(), params.control_rate);
    std::printf("  allocations per tick: %g; SCHED_FIFO %s, memory %s\n", per_tick, rt.fifo ? "yes" : "no",
                rt.memory_locked ? "locked" : "not locked");
    if (o.turning) {
      std::printf("  command-change ticks: median %.2f us vs steady %.2f us (%+.2f us); CPU time p99 %.2f us, "
                  "worst %.2f us; %zu changes, %d clamped\n",
                  out["change_median_us"].get<double>(), out["steady_median_us"].get<double>(),
                  out["change_median_us"].get<double>() - out["steady_median_us"].get<double>(),
                  out["change_cpu_p99_us"].get<double>(), worst_change_cpu_us, changed.size(), clamped_changes);
    }
  }
  return kExitOk;
}

struct SimBenchOptions {
  std::vector<std::string> scenarios;
  int repeats = 3;
  bool json = false;
  std::string plant;  // a plant profile for every scenario (empty: each scenario's own)
};

// `leggo bench sim`: each scenario run `repeats` times headless into a
// scratch folder; the medians of the real-time factor and of the share of the
// closed loop's wall time spent outside mj_step.
int runSim(const SimBenchOptions& o) {
  std::vector<std::string> scenarios = o.scenarios;
  if (scenarios.empty()) {
    scenarios = {defaultConfigPath("scenarios/flat_tripod.yaml"), defaultConfigPath("scenarios/rough_terrain.yaml")};
  }
  nlohmann::json out = nlohmann::json::object();
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("leggo_bench_sim_" + std::to_string(::getpid()));
  for (const auto& path : scenarios) {
    sim::Scenario scenario;
    std::string plant;
    try {
      scenario = sim::loadScenario(path);
      if (!o.plant.empty()) scenario.plant = o.plant;
      plant = sim::loadPlantProfile(scenario.plant).name;  // a bad profile is bad input, before any run
    } catch (const config::ConfigError& e) {
      std::cerr << "leggo bench: " << e.what() << "\n";
      return kExitBadInput;
    }
    std::vector<double> rtf, outside;
    bool fell = false;
    for (int r = 0; r < o.repeats; ++r) {
      sim::RunOptions options;
      options.out_dir = (scratch / scenario.name).string();
      try {
        const sim::RunResult result = sim::runScenario(scenario, options);
        fell = fell || result.fell;
        rtf.push_back(result.metrics.real_time_factor);
        outside.push_back(result.metrics.outside_step_share);
      } catch (const std::exception& e) {
        std::cerr << "leggo bench: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
    out[scenario.name] = {{"plant", plant},
                          {"real_time_factor_median", diagnostics::percentile(rtf, 0.5)},
                          {"outside_step_share_median", diagnostics::percentile(outside, 0.5)},
                          {"real_time_factor", rtf},
                          {"outside_step_share", outside},
                          {"fell", fell}};
    if (!o.json) {
      std::printf("%-22s %-10s real-time factor %5.1f (median of %d: %s), outside mj_step %4.1f %% (%s)\n",
                  scenario.name.c_str(), plant.c_str(), diagnostics::percentile(rtf, 0.5), o.repeats, nlohmann::json(rtf).dump().c_str(),
                  100.0 * diagnostics::percentile(outside, 0.5), nlohmann::json(outside).dump().c_str());
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  if (o.json) std::cout << out.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Runner addBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  CLI::App* tick = bench->add_subcommand("tick", "time one full six-leg controller tick");
  tick->add_flag("--json", o->json, "print machine-readable JSON");
  tick->add_flag("!--no-realtime", o->realtime, "skip SCHED_FIFO and mlockall");
  tick->add_flag("--turning", o->turning, "change the command's direction every 100 ms; report those ticks apart");
  tick->add_option("--ticks", o->ticks, "ticks to time")->check(CLI::Range(100, 10000000))->capture_default_str();
  tick->add_option("--robot", o->files.robot, "robot description YAML")->default_str("config/robots/bruce.yaml");
  tick->add_option("--gaits", o->files.gaits, "gait table YAML")->default_str("config/gaits.yaml");
  tick->add_option("--controller", o->files.controller, "controller YAML")->default_str("config/controller.yaml");
  auto so = std::make_shared<SimBenchOptions>();
  CLI::App* simb = bench->add_subcommand("sim", "real-time factor and time outside mj_step of scenarios");
  simb->add_option("scenarios", so->scenarios, "scenario files (default: flat_tripod and rough_terrain)");
  simb->add_option("--repeats", so->repeats, "runs per scenario")->check(CLI::Range(1, 50))->capture_default_str();
  simb->add_flag("--json", so->json, "print machine-readable JSON");
  simb->add_option("--plant", so->plant, "plant profile YAML for every scenario (default: each scenario's own)");
  return [o, so, tick, simb]() {
    if (tick->parsed()) return runTick(*o);
    if (simb->parsed()) return runSim(*so);
    return kExitBadInput;
  };
}

}  // namespace leggo::app
