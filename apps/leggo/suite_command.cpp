// `leggo suite paper [--out DIR] [--jobs N]`: every experiment of the paper
// (scenarios/paper/suite.yaml), run in parallel as `leggo run` processes, and
// one report over all of them.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <optional>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "output_errors.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/locomotion/locomotion_model.hpp"
#include "leggo/experiment/scenario.hpp"
#include "report.hpp"
#include "run_pool.hpp"
#include "suite_fault_phases.hpp"

namespace leggo::app {
namespace {

namespace fs = std::filesystem;

struct SuiteRun {
  std::string name;
  std::string variant;     // the suite's variant (controller and plant) it runs in; empty: none
  fs::path scenario_file;  // the resolved scenario, written by the suite
  bool video = false;

  fs::path folder(const fs::path& out) const { return out / "runs" / variant / name; }  // runs/NAME without a variant
  std::string label() const { return variant.empty() ? name : variant + "/" + name; }
};

// One configuration every run of a suite is repeated in: a controller mode
// and, optionally, another plant profile (the ideal plant's baseline).
struct Variant {
  std::string name;
  std::optional<control::ControllerMode> mode;
  std::string plant;  // empty: the scenario's
  bool video = true;  // whether this variant renders the runs that ask for video
  int seeds = 0;      // at most this many seeds of a repeated run (0: all it asks for)
};

std::vector<Variant> readVariants(config::Section& root, const fs::path& dir) {
  if (!root.has("variants")) return {Variant{"", std::nullopt, "", true, 0}};  // a suite without variants: each run once, as its scenario says
  std::vector<Variant> variants;
  for (config::Section item : root.list("variants", "each run once per variant: [{name, mode, plant}]")) {
    Variant v;
    v.name = item.text("name", "variant name (a plain folder name)");
    if (!io::isPlainName(v.name)) item.fail("name", "'" + v.name + "' is not a plain folder name");
    for (const Variant& other : variants)
      if (other.name == v.name) item.fail("name", "'" + v.name + "' names two variants");
    if (item.has("mode")) v.mode = config::readControllerMode(item, "paper or closed_loop");
    if (item.has("plant")) {
      v.plant = (dir / item.text("plant", "plant profile file, relative to the manifest")).lexically_normal().string();
      std::error_code ec;
      if (!fs::is_regular_file(v.plant, ec)) item.fail("plant", "no such plant profile: " + v.plant);
    }
    if (item.has("video")) v.video = item.boolean("video", "render the runs that ask for video");
    if (item.has("seeds"))
      v.seeds = static_cast<int>(item.integer("seeds", 1, 100, "", "at most this many seeds of a repeated run"));
    item.finish();
    variants.push_back(v);
  }
  if (variants.empty()) root.fail("variants", "lists no variant");
  return variants;
}

// The runs a suite manifest asks for, each scenario resolved and written
// into the suite's folder (seeds and sweep speeds applied).
constexpr int kMaxSweepPoints = 100;
constexpr long long kMaxSuiteSeed = 1000000;

// What a suite item may change of the scenario it names, so that a suite
// references the shipped scenarios instead of copying them: a name (its own
// run folder), a description, the step frequency and the distance.
void applyOverrides(config::Section& item, experiment::Scenario& s) {
  if (item.has("name")) {
    s.name = item.text("name", "run name (a plain folder name)");
    if (!io::isPlainName(s.name)) item.fail("name", "'" + s.name + "' is not a plain folder name");
  }
  if (item.has("description")) s.description = item.text("description", "what the run is");
  s.step_frequency = item.numberOr("step_frequency", s.step_frequency, {0.05, 10.0}, "Hz", "step frequency");
  s.distance = item.numberOr("distance", s.distance, config::nonNegative(1e4), "m", "stop when walked this far");
}

// Writes one experiment's runs: (scenario, run name, with video, which of the
// repeats it is: 1..N, 0 for a single run).
using EmitRun = std::function<void(const experiment::Scenario&, const std::string&, bool, int)>;

// One item of the suite's `runs`: its scenario, once or once per seed.
void planItem(config::Section& item, const fs::path& dir, const EmitRun& emit) {
  const std::string file = (dir / item.text("scenario", "scenario file, relative to the manifest")).string();
  experiment::Scenario base = experiment::loadScenario(file);
  applyOverrides(item, base);
  const bool video = item.has("video") && item.boolean("video", "render a video of this item's first run");
  // Development seeds are 1-999, evaluation seeds 1001 and up (CONTRIBUTING.md).
  const long long first = item.has("first_seed")
                              ? item.integer("first_seed", 0, kMaxSuiteSeed, "", "the first seed (a single run: its seed)")
                              : 1;
  if (item.has("seeds")) {
    const long long count = item.integer("seeds", 1, 100, "", "number of repeats, seeds first_seed..first_seed+N-1");
    for (int k = 1; k <= static_cast<int>(count); ++k) {
      experiment::Scenario s = base;
      s.seed = static_cast<std::uint64_t>(first + k - 1);
      emit(s, base.name + "_seed" + std::to_string(s.seed), video && k == 1, k);
    }
  } else {
    if (item.has("first_seed")) base.seed = static_cast<std::uint64_t>(first);
    emit(base, base.name, video, 0);
  }
  item.finish();
}

struct SuitePlan {
  std::vector<SuiteRun> runs;
  std::optional<PooledRun> fault_phases;  // run after `runs`, with the jobs the suite was given
};

SuitePlan planSuite(const std::string& manifest, const fs::path& out, int jobs, bool full_fault_sweep) {
  config::Section root = config::Section::parseFile(manifest);
  root.text("name", "suite name");
  const fs::path dir = fs::path(manifest).parent_path();
  const std::vector<Variant> variants = readVariants(root, dir);
  std::vector<SuiteRun> runs;
  // `seed_index`: which of a repeated run's seeds this is (1..N), 0 for a single run.
  const EmitRun emit = [&](const experiment::Scenario& base, const std::string& name, bool video, int seed_index) {
    for (const Variant& v : variants) {
      if (v.seeds > 0 && seed_index > v.seeds) continue;
      experiment::Scenario s = base;
      s.name = name;
      if (v.mode) s.mode = v.mode;
      if (!v.plant.empty()) s.plant = v.plant;
      fs::create_directories(out / "scenarios" / v.name);
      const fs::path file = out / "scenarios" / v.name / (name + ".yaml");
      io::writeFileAtomically(file, experiment::scenarioYaml(s), "suite scenario");
      runs.push_back({name, v.name, file, video && v.video});
    }
  };
  for (config::Section item : root.list("runs", "the experiments: [{scenario, seeds}]")) planItem(item, dir, emit);
  if (root.has("sweep")) {
    config::Section sweep = root.section("sweep", "the speed sweep");
    const experiment::Scenario base = experiment::loadScenario((dir / sweep.text("scenario", "scenario to sweep")).string());
    const double stride = sweep.number("stride", {0.01, 2.0}, "m", "stride kept across speeds");
    const double from = sweep.number("from", {0.01, 10.0}, "m/s", "first speed");
    // Up to the top speed the command limiter allows the tripod straight
    // ahead (the joints' envelope and the workspace, locomotion_model.hpp),
    // unless told: it is walked at the step frequency it needs.
    const config::ControllerConfig controller = config::loadController(base.controller, base.controller_overrides);
    const model::RobotModel robot = config::loadRobot(base.robot);
    const gait::GaitTable gaits = config::loadGaits(base.gaits);
    const locomotion::LocomotionModel limits(robot, controller.locomotion, gaits);
    const int tripod = limits.gaitIndex("tripod");
    if (tripod < 0) sweep.fail("scenario", base.gaits + " has no tripod gait, which the sweep walks");
    const locomotion::LocomotionModel::TopSpeed top = limits.topSpeed(tripod);
    const double to = sweep.numberOr("to", top.speed, {0.01, 10.0}, "m/s",
                                     "last speed (default: the top speed the command limiter allows)");
    const double step = sweep.number("step", {0.01, 10.0}, "m/s", "speed step");
    const auto sweep_seed = static_cast<std::uint64_t>(
        sweep.has("seed") ? sweep.integer("seed", 0, kMaxSuiteSeed, "", "the seed of every sweep point") : 1);
    if (to < from) sweep.fail("to", "the last speed must not be below the first");
    // A bound on the loop, whatever the numbers: at most kMaxSweepPoints runs.
    if ((to - from) / step + 1.0 > kMaxSweepPoints) {
      sweep.fail("step", "gives " + std::to_string(static_cast<long long>(std::min((to - from) / step + 1.0, 1e15))) +
                             " sweep points; at most " + std::to_string(kMaxSweepPoints) + " are allowed");
    }
    sweep.finish();
    const double duty = limits.gait(tripod).duty_factor;  // f = v · duty / stride
    // Above the frequency the top speed needs, a longer stride instead.
    const double f_max = top.frequency > 0.0 ? top.frequency : controller.locomotion.max_frequency;
    std::vector<double> speeds;
    for (int k = 0; from + k * step < to - 1e-6; ++k) speeds.push_back(from + k * step);
    speeds.push_back(to);
    for (const double v : speeds) {
      experiment::Scenario s = base;
      for (auto& p : s.command)
        if (p.twist.vx != 0.0) p.twist.vx = v;
      s.step_frequency = std::clamp(v * duty / stride, controller.locomotion.min_frequency, f_max);
      s.seed = sweep_seed;
      char name[32];
      std::snprintf(name, sizeof name, "sweep_v%.2f", v);
      emit(s, name, false, 0);
    }
  }
  std::optional<PooledRun> fault_phases = planFaultPhases(root, out, jobs, full_fault_sweep);
  root.finish();
  return {runs, fault_phases};
}

struct SuiteOptions {
  std::string name = "paper";
  std::string out;
  int jobs = 0;
  bool full_fault_sweep = false;
  bool quiet = false;
};

int runSuite(const SuiteOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out.empty() ? fs::path("runs") / ("suite_" + o.name) : fs::path(o.out);
  const std::string manifest = defaultConfigPath("scenarios/" + o.name + "/suite.yaml");
  const int jobs = o.jobs > 0 ? o.jobs : defaultJobs();
  SuitePlan plan;
  try {
    io::claimOutputFolder(out, "--out");
    plan = planSuite(manifest, out, jobs, o.full_fault_sweep);
    for (const SuiteRun& r : plan.runs) fs::create_directories(out / "runs" / r.variant);
  } catch (const std::exception& e) {  // bad input, or a folder that cannot be written (io::OutputError, fs)
    return exitFor("suite", e);
  }
  std::vector<SuiteRun>& runs = plan.runs;
  // The longest runs (with video) first, so that they do not trail at the end.
  std::stable_partition(runs.begin(), runs.end(), [](const SuiteRun& r) { return r.video; });
  std::printf("suite %s: %zu runs, %d at a time -> %s\n", o.name.c_str(), runs.size(), jobs, out.string().c_str());
  if (plan.fault_phases) std::printf("  then the %s\n", plan.fault_phases->label.c_str());
  std::fflush(stdout);
  std::vector<PooledRun> pooled;
  for (const SuiteRun& r : runs) {
    PooledRun p{r.label(), {"run", r.scenario_file.string(), "--out", r.folder(out).string(), "--quiet"},
                r.folder(out).string() + ".txt"};
    if (r.video) p.args.push_back("--video");
    pooled.push_back(p);
  }
  PoolResult pool = runPool(pooled, jobs, progressOutput(o.quiet, stdout));
  bool failed = false;
  const char* faults_stopped = "";
  if (pool.signal == 0 && plan.fault_phases) {
    // One process that runs its own `jobs` at a time and prints its progress.
    // Its own lines say its progress; the pool's only its outcome.
    if (o.quiet) plan.fault_phases->args.push_back("--quiet");
    const PoolResult faults = runPool({*plan.fault_phases}, 1, o.quiet ? ProgressOutput::Quiet : ProgressOutput::Lines);
    pool.signal = faults.signal;
    if (faults.signal != 0) faults_stopped = " (then the fault phases were stopped)";
    failed = faults.status[0] != kExitOk;
  }
  const std::vector<int>& status = pool.status;
  if (pool.signal != 0) {
    // A report over part of a suite would give verdicts on what ran first.
    std::size_t finished = 0;
    for (const int s : status) finished += ranToItsEnd(s) ? 1U : 0U;
    std::fprintf(stderr, "leggo suite: interrupted by %s: %zu of %zu runs finished%s, no report written (each run's "
                 "folder is kept; leggo report FOLDER... reports on any of them)\n",
                 strsignal(pool.signal), finished, runs.size(), faults_stopped);
    return exitForSignal(pool.signal);
  }
  std::vector<std::string> folders;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const fs::path folder = runs[i].folder(out);
    std::error_code ec;
    if (fs::exists(folder / "metrics.json", ec)) folders.push_back(folder.string());
    failed = failed || !ranToItsEnd(status[i]);
  }
  std::error_code ec;
  const fs::path faults = faultPhasesFolder(out);
  const int report = makeReport(folders, out.string(),
                                fs::exists(faults / "summary.json", ec) ? faults.string() : std::string());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("suite %s: %.1f s wall time; report: %s\n", o.name.c_str(), wall, (out / "report.html").string().c_str());
  if (report != kExitOk) return report;
  return failed ? 1 : kExitOk;
}

}  // namespace

Runner addSuiteCommand(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  CLI::App* cmd = app.add_subcommand("suite", "run a suite of experiments in parallel and report on them");
  cmd->add_option("name", o->name, "suite: scenarios/<name>/suite.yaml")->capture_default_str();
  cmd->add_option("--out", o->out, "suite folder (default runs/suite_<name>)");
  cmd->add_option("--jobs", o->jobs, "runs at a time (default: all cores)")->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", o->quiet, "no progress display: only failures, and the report's path at the end");
  cmd->add_flag("--full-fault-sweep", o->full_fault_sweep,
                "the fault phases of every fault type on every leg, not the manifest's subset (its wall "
                "time: docs/results/fault_phases.md)");
  return [o]() { return runSuite(*o); };
}

}  // namespace leggo::app
