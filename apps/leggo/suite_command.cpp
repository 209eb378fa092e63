// `leggo suite paper [--out DIR] [--jobs N]`: every experiment of the paper
// (scenarios/paper/suite.yaml), run in parallel as `leggo run` processes, and
// one report over all of them.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/sim/scenario.hpp"
#include "report.hpp"

extern char** environ;

namespace leggo::app {
namespace {

namespace fs = std::filesystem;

struct SuiteRun {
  std::string name;
  fs::path scenario_file;  // the resolved scenario, written by the suite
  bool video = false;
};

// The runs a suite manifest asks for, each scenario resolved and written
// into the suite's folder (seeds and sweep speeds applied).
constexpr int kMaxSweepPoints = 100;

// What a suite item may change of the scenario it names, so that a suite
// references the shipped scenarios instead of copying them: a name (its own
// run folder), a description, the step frequency and the distance.
void applyOverrides(config::Section& item, sim::Scenario& s) {
  if (item.has("name")) {
    s.name = item.text("name", "run name (a plain folder name)");
    if (!io::isPlainName(s.name)) item.fail("name", "'" + s.name + "' is not a plain folder name");
  }
  if (item.has("description")) s.description = item.text("description", "what the run is");
  s.step_frequency = item.numberOr("step_frequency", s.step_frequency, config::positive(10.0), "Hz", "step frequency");
  s.distance = item.numberOr("distance", s.distance, config::nonNegative(1e4), "m", "stop when walked this far");
}

std::vector<SuiteRun> planSuite(const std::string& manifest, const fs::path& out) {
  config::Section root = config::Section::parseFile(manifest);
  root.text("name", "suite name");
  const fs::path dir = fs::path(manifest).parent_path();
  fs::create_directories(out / "scenarios");
  std::vector<SuiteRun> runs;
  auto emit = [&](sim::Scenario s, const std::string& name, bool video) {
    s.name = name;
    const fs::path file = out / "scenarios" / (name + ".yaml");
    io::writeFileAtomically(file, sim::scenarioYaml(s), "suite scenario");
    runs.push_back({name, file, video});
  };
  for (config::Section item : root.list("runs", "the experiments: [{scenario, seeds}]")) {
    const std::string file = (dir / item.text("scenario", "scenario file, relative to the manifest")).string();
    sim::Scenario base = sim::loadScenario(file);
    applyOverrides(item, base);
    const bool video = item.has("video") && item.boolean("video", "render a video of this item's first run");
    if (item.has("seeds")) {
      const long long count = item.integer("seeds", 1, 100, "", "number of repeats, seeds 1..N");
      for (int k = 1; k <= static_cast<int>(count); ++k) {
        sim::Scenario s = base;
        s.seed = static_cast<std::uint64_t>(k);
        emit(s, base.name + "_seed" + std::to_string(k), video && k == 1);
      }
    } else {
      emit(base, base.name, video);
    }
    item.finish();
  }
  if (root.has("sweep")) {
    config::Section sweep = root.section("sweep", "the speed sweep");
    const sim::Scenario base = sim::loadScenario((dir / sweep.text("scenario", "scenario to sweep")).string());
    const double stride = sweep.number("stride", config::positive(2.0), "m", "stride kept across speeds");
    const double from = sweep.number("from", config::positive(10.0), "m/s", "first speed");
    const double to = sweep.number("to", config::positive(10.0), "m/s", "last speed");
    const double step = sweep.number("step", config::positive(10.0), "m/s", "speed step");
    if (to < from) sweep.fail("to", "the last speed must not be below the first");
    // A bound on the loop, whatever the numbers: at most kMaxSweepPoints runs.
    if ((to - from) / step + 1.0 > kMaxSweepPoints) {
      sweep.fail("step", "gives " + std::to_string(static_cast<long long>(std::min((to - from) / step + 1.0, 1e15))) +
                             " sweep points; at most " + std::to_string(kMaxSweepPoints) + " are allowed");
    }
    sweep.finish();
    const config::ControllerConfig controller = config::loadController(base.controller);
    const double duty = 0.5;  // the tripod's: f = v · duty / stride
    const int points = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
    for (int k = 0; k < points; ++k) {
      const double v = from + k * step;
      sim::Scenario s = base;
      for (auto& p : s.command)
        if (p.twist.vx != 0.0) p.twist.vx = v;
      s.step_frequency = std::clamp(v * duty / stride, controller.locomotion.min_frequency, controller.locomotion.max_frequency);
      s.seed = 1;
      char name[32];
      std::snprintf(name, sizeof name, "sweep_v%.2f", v);
      emit(s, name, false);
    }
  }
  root.finish();
  return runs;
}

int spawnRun(const std::string& leggo, const SuiteRun& run, const fs::path& out, pid_t& pid) {
  const std::string scenario = run.scenario_file.string();
  const std::string folder = (out / "runs" / run.name).string();
  const std::string log = (out / "runs" / (run.name + ".txt")).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> args = {leggo, "run", scenario, "--out", folder};
  if (run.video) args.push_back("--video");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid, leggo.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}

struct SuiteOptions {
  std::string name = "paper";
  std::string out;
  int jobs = 0;
};

int runSuite(const SuiteOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out.empty() ? fs::path("runs") / ("suite_" + o.name) : fs::path(o.out);
  const std::string manifest = defaultConfigPath("scenarios/" + o.name + "/suite.yaml");
  std::vector<SuiteRun> runs;
  try {
    io::claimOutputFolder(out, "--out");
    runs = planSuite(manifest, out);
    fs::create_directories(out / "runs");
  } catch (const config::ConfigError& e) {
    std::cerr << "leggo suite: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const io::OutputRefused& e) {
    std::cerr << "leggo suite: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // io::OutputError, fs::filesystem_error
    std::cerr << "leggo suite: cannot write the suite folder " << out.string() << ": " << e.what() << "\n";
    return 1;
  }
  // The longest runs (with video) first, so that they do not trail at the end.
  std::stable_partition(runs.begin(), runs.end(), [](const SuiteRun& r) { return r.video; });
  const std::string leggo = fs::read_symlink("/proc/self/exe").string();
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("suite %s: %zu runs, %d at a time -> %s\n", o.name.c_str(), runs.size(), jobs, out.string().c_str());

  std::map<pid_t, std::size_t> running;
  std::vector<int> status(runs.size(), -1);
  std::size_t next = 0, done = 0;
  while (done < runs.size()) {
    while (next < runs.size() && static_cast<int>(running.size()) < jobs) {
      pid_t pid = 0;
      if (spawnRun(leggo, runs[next], out, pid) != 0) {
        std::cerr << "leggo suite: cannot start " << runs[next].name << "\n";
        status[next] = 1;
        ++done;
      } else {
        running[pid] = next;
      }
      ++next;
    }
    int ws = 0;
    const pid_t pid = wait(&ws);
    if (pid < 0) break;
    const std::size_t i = running[pid];
    running.erase(pid);
    status[i] = WIFEXITED(ws) ? WEXITSTATUS(ws) : 1;
    ++done;
    const char* what = status[i] == 0 ? "ok" : status[i] == kExitFell ? "fell" : "FAILED";
    std::printf("  [%zu/%zu] %-26s %s\n", done, runs.size(), runs[i].name.c_str(), what);
    std::fflush(stdout);
  }
  std::vector<std::string> folders;
  bool failed = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const fs::path folder = out / "runs" / runs[i].name;
    std::error_code ec;
    if (fs::exists(folder / "metrics.json", ec)) folders.push_back(folder.string());
    failed = failed || (status[i] != 0 && status[i] != kExitFell);
  }
  const int report = makeReport(folders, out.string());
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
  return [o]() { return runSuite(*o); };
}

}  // namespace leggo::app
