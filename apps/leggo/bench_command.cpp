// `leggo bench sim [SCENARIO...]`: real-time factor and the share of time
// spent outside mj_step, medians over repeated runs.
// `leggo bench tick [--json] [--ticks N] [--turning]`: the cost of one full
// six-leg controller tick (Locomotion Engine + Tip Controller), timed tick by
// tick on a kinematic plant walking the tripod gait at 0.5 m/s, with the heap
// allocations made inside the ticks counted. With --turning the command
// changes direction every 100 ms (some of the new commands clamped), and the
// ticks that receive a new command are reported apart from the steady ones:
// medians of wall time, and the worst command-change tick's thread CPU time.
// With --path the controller follows a path of 4096 points (its capacity)
// instead of the command, its localization on, and a SLAM's pose, 0.2 s
// late, is fused every second inside the tick that takes it: those ticks are
// reported apart too, their worst case with them.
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
#include "leggo/experiment/scenario_runner.hpp"
#include <filesystem>
#include <unistd.h>

namespace leggo::app {
namespace {

struct BenchOptions {
  bool json = false;
  bool realtime = true;
  bool turning = false;
  bool path = false;
  int ticks = 40000;
  ConfigFiles files;
};

// The plant follows the commanded joints, so the controller sees a walk.
void followCommand(const control::Controller& controller, plant::PlantState& state) {
  for (int i = 0; i < model::kNumLegs; ++i) {
    state.q.segment<3>(3 * i) = controller.tipController().leg(i).q_des;
    state.qd.segment<3>(3 * i) = controller.tipController().leg(i).qd_des;
  }
}

// The n-th command of --turning: heading steps by 67°, turn rate and speed
// cycle, so that some commands are clamped.
trajectory::Twist turningCommand(int n) {
  const double heading = 1.17 * n;
  const double speed = 0.1 + 0.5 * std::fmod(0.37 * n, 1.0);
  return {speed * std::cos(heading), speed * std::sin(heading), 0.4 * std::sin(2.3 * heading)};
}

// A SLAM's pose of the body 0.2 s ago, 2 cm off the odometry then.
control::PoseCorrection slamPose(const control::Controller& controller, double now) {
  const control::BodyEstimate& e = controller.estimate();
  control::PoseCorrection c;
  c.stamp = now - 0.2;
  c.x = e.position.x() - 0.2 * e.velocity.x() + 0.02;
  c.y = e.position.y() - 0.2 * e.velocity.y();
  c.yaw = 0.0;
  c.covariance = 1e-4 * Eigen::Matrix3d::Identity();
  return c;
}

// A zigzag ahead of the body, 2.5 cm a point, as many as the follower holds.
std::vector<control::Waypoint> benchPath(const control::Controller& controller) {
  std::vector<control::Waypoint> path(control::PathFollowerData::kCapacity);
  const double x0 = controller.mapEstimate().position.x(), y0 = controller.mapEstimate().position.y();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double s = 0.025 * static_cast<double>(i);
    path[i] = {x0 + s, y0 + 0.5 * std::sin(0.2 * s), 0.0, false};
  }
  return path;
}

double cpuMicros(const timespec& from, const timespec& to) {
  return 1e6 * static_cast<double>(to.tv_sec - from.tv_sec) + 1e-3 * static_cast<double>(to.tv_nsec - from.tv_nsec);
}

struct TickSamples {
  std::vector<double> steady, changed;       // wall time per tick, us: without and with a new command
  std::vector<double> change_cpu;             // thread CPU time of command-change ticks, us
  std::vector<double> corrected;              // wall time of ticks that fused a pose correction (--path), us
  std::size_t allocations = 0;
  int clamped_changes = 0;
};

TickSamples timeTicks(control::Controller& controller, plant::PlantState& state, const BenchOptions& o) {
  TickSamples t;
  for (auto* v : {&t.steady, &t.changed, &t.change_cpu, &t.corrected}) v->reserve(static_cast<std::size_t>(o.ticks));
  plant::JointCommand command;
  const int change_every = static_cast<int>(std::lround(0.1 / controller.period()));  // 100 ms
  trajectory::Twist current{0.5, 0.0, 0.0};
  using Clock = std::chrono::steady_clock;
  for (int k = 0; k < o.ticks; ++k) {
    const bool change = o.turning && k % change_every == 0;
    if (change) current = turningCommand(k / change_every);
    timespec c0{}, c1{};
    const std::size_t before = diagnostics::allocationCount();
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto t0 = Clock::now();
    state.time += controller.period();
    const bool correct = o.path && k % 800 == 400;  // once a second at 800 Hz
    if (correct) controller.correctPose(slamPose(controller, state.time), state.time);
    controller.tick(state, current, command);
    const auto t1 = Clock::now();
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    t.allocations += diagnostics::allocationCount() - before;
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    (correct ? t.corrected : change ? t.changed : t.steady).push_back(us);
    if (change) {
      t.change_cpu.push_back(cpuMicros(c0, c1));
      if (controller.locomotionOutput().limit.clamped()) ++t.clamped_changes;
    }
    followCommand(controller, state);
  }
  return t;
}

nlohmann::json tickReport(const TickSamples& t, const BenchOptions& o, double control_rate,
                          const runtime::RealTimeStatus& rt) {
  std::vector<double> all = t.steady;
  all.insert(all.end(), t.changed.begin(), t.changed.end());
  all.insert(all.end(), t.corrected.begin(), t.corrected.end());
  nlohmann::json out = {{"median_us", diagnostics::percentile(all, 0.5)},
                        {"p99_us", diagnostics::percentile(all, 0.99)},
                        {"p999_us", diagnostics::percentile(all, 0.999)},
                        {"max_us", diagnostics::percentile(all, 1.0)},
                        {"allocations_per_tick", static_cast<double>(t.allocations) / o.ticks},
                        {"ticks", o.ticks},
                        {"budget_us", 1e6 / control_rate},
                        {"sched_fifo", rt.fifo},
                        {"memory_locked", rt.memory_locked},
                        {"turning", o.turning},
                        {"path", o.path},
#ifdef NDEBUG
                        {"build", "release"}
#else
                        {"build", "debug"}
#endif
  };
  if (o.path) {
    out["correction_ticks"] = t.corrected.size();
    out["correction_median_us"] = diagnostics::percentile(t.corrected, 0.5);
    out["correction_max_us"] = diagnostics::percentile(t.corrected, 1.0);
  }
  if (o.turning) {
    out["steady_median_us"] = diagnostics::percentile(t.steady, 0.5);
    out["change_median_us"] = diagnostics::percentile(t.changed, 0.5);
    out["change_ticks"] = t.changed.size();
    out["clamped_changes"] = t.clamped_changes;
    out["worst_change_cpu_us"] = diagnostics::percentile(t.change_cpu, 1.0);
    out["change_cpu_median_us"] = diagnostics::percentile(t.change_cpu, 0.5);
    out["change_cpu_p99_us"] = diagnostics::percentile(t.change_cpu, 0.99);
  }
  return out;
}

void printTickReport(const nlohmann::json& out, const BenchOptions& o, double control_rate) {
  std::printf("controller tick, six legs, tripod %s on a kinematic plant, %d ticks\n",
              o.path ? "following a path at 0.5 m/s" : o.turning ? "with a new direction every 100 ms" : "0.5 m/s", o.ticks);
  std::printf("  median %.2f us, p99 %.2f us, p99.9 %.2f us, max %.2f us (budget %.0f us at %.0f Hz)\n",
              out["median_us"].get<double>(), out["p99_us"].get<double>(), out["p999_us"].get<double>(),
              out["max_us"].get<double>(), out["budget_us"].get<double>(), control_rate);
  std::printf("  allocations per tick: %g; SCHED_FIFO %s, memory %s\n", out["allocations_per_tick"].get<double>(),
              out["sched_fifo"].get<bool>() ? "yes" : "no", out["memory_locked"].get<bool>() ? "locked" : "not locked");
  if (o.path) {
    std::printf("  following a path of %zu points; ticks that fused a pose correction: median %.2f us, worst %.2f us "
                "(%zu of them)\n", control::PathFollowerData::kCapacity, out["correction_median_us"].get<double>(),
                out["correction_max_us"].get<double>(), out["correction_ticks"].get<std::size_t>());
  }
  if (o.turning) {
    std::printf("  command-change ticks: median %.2f us vs steady %.2f us (%+.2f us); their CPU time median %.2f us, "
                "p99 %.2f us, worst %.2f us; %zu changes, %d clamped\n",
                out["change_median_us"].get<double>(), out["steady_median_us"].get<double>(),
                out["change_median_us"].get<double>() - out["steady_median_us"].get<double>(),
                out["change_cpu_median_us"].get<double>(), out["change_cpu_p99_us"].get<double>(), out["worst_change_cpu_us"].get<double>(),
                out["change_ticks"].get<std::size_t>(), out["clamped_changes"].get<int>());
  }
}

int runTick(const BenchOptions& o) {
  const Configuration loaded = loadConfiguration(o.files);
  control::ControllerParams params = loaded.controller;
  params.localization.enabled = params.localization.enabled || o.path;
  control::Controller controller(loaded.robot, params, loaded.gaits, "tripod");
  plant::PlantState state;
  state.q = controller.standingPosture();
  plant::JointCommand command;
  for (int k = 0; k < 2000; ++k) {  // start-up and warm caches
    state.time += controller.period();
    controller.tick(state, {0.5, 0.0, 0.0}, command);
    followCommand(controller, state);
  }
  if (o.path && controller.setPath(benchPath(controller), 0.5, 0.2) != control::PathError::None) {
    std::cerr << "leggo bench: the benchmark's path was refused\n";
    return 1;
  }
  // As the control loop would run: locked memory, SCHED_FIFO (when allowed).
  runtime::RealTimeStatus rt;
  if (o.realtime) rt = runtime::enableRealTime();
  if (o.realtime && !rt.message.empty()) std::cerr << "leggo bench: " << rt.message << "\n";

  const TickSamples samples = timeTicks(controller, state, o);
  const nlohmann::json out = tickReport(samples, o, loaded.controller.control_rate, rt);
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    printTickReport(out, o, loaded.controller.control_rate);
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
    experiment::Scenario scenario = experiment::loadScenario(inputFile(path));
    if (!o.plant.empty()) scenario.plant = o.plant;
    const std::string plant = sim::loadPlantProfile(scenario.plant, scenario.plant_overrides).name;  // a bad profile is bad input, before any run
    std::vector<double> rtf, outside;
    bool fell = false;
    for (int r = 0; r < o.repeats; ++r) {
      experiment::RunOptions options;
      options.out_dir = (scratch / scenario.name).string();
      const experiment::RunResult result = experiment::runScenario(scenario, options);
      fell = fell || result.fell;
      rtf.push_back(result.metrics.real_time_factor);
      outside.push_back(result.metrics.outside_step_share);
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
  tick->add_flag("--path", o->path, "follow a path of the follower's full capacity, a SLAM pose fused every second; "
                 "report the fusing ticks apart");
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
