// `leggo run SCENARIO [--out DIR] [--seed N] [--video] [--log csv|hdf5|both]`: one simulated
// experiment, headless, into a run folder (log.csv, metrics.json,
// scenario.yaml, and video.mp4 with --video).
// Exit status: 0 complete, 1 the run could not be written (e.g. a full disk),
// 2 bad input, 3 the robot fell, 128 + N after signal N (SIGINT 130,
// SIGTERM 143, SIGHUP 129, SIGQUIT 131, SIGUSR1 138, SIGUSR2 140: the run
// stops and its folder is kept).
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "log_kinds.hpp"
#include "mode_option.hpp"
#include "output_errors.hpp"
#include "progress_display.hpp"
#include "run_pool.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/experiment/scenario_runner.hpp"

namespace leggo::app {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
extern "C" void onStopSignal(int signo) {
  g_signal.store(signo);
  g_interrupted.store(true);
}

// Ctrl-C, `timeout`/schedulers (SIGTERM; Slurm's --signal warns with
// SIGUSR1), a closed terminal (SIGHUP) and SIGQUIT all end the run the same
// way: the loop stops, the folder is published marked complete: false, and
// the run says which signal it was (SIGQUIT and SIGUSR1 used to end it
// silently, leaving D.partial).
void handleStopSignals(bool on) {
  struct sigaction sa {};
  sa.sa_handler = on ? onStopSignal : SIG_DFL;
  sigemptyset(&sa.sa_mask);
  sigset_t stops;
  sigemptyset(&stops);
  for (int signo : stopSignals()) {
    sigaction(signo, &sa, nullptr);
    sigaddset(&stops, signo);
  }
  // A batch starts its runs with these blocked (run_pool.cpp): one that came
  // before the handlers is delivered now, to them.
  if (on) sigprocmask(SIG_UNBLOCK, &stops, nullptr);
}

struct RunCliOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed, plant_seed, terrain_seed;
  bool video = false;
  std::string log = "csv";  // log_kinds.hpp
  std::string mode;  // empty: the scenario's or controller file's
  std::string estimator;  // alike
  bool quiet = false;     // no progress display
};

int run(const RunCliOptions& o) {
  // First: a stop signal while the scenario loads (a batch stopped just as
  // it started this run) is answered like one during the run, not by dying.
  handleStopSignals(true);
  experiment::Scenario scenario = experiment::loadScenario(inputFile(o.scenario));
  applyMode(o.mode, scenario);
  applyEstimator(o.estimator, scenario);
  experiment::RunOptions options;
  // The loader allows only plain names, so the default stays inside runs/.
  options.out_dir = o.out.empty() ? "runs/" + scenario.name : o.out;
  options.seed = o.seed;
  options.plant_seed = o.plant_seed;
  options.terrain_seed = o.terrain_seed;
  options.video = o.video;
  parseLogKinds(o.log, options);
  options.stop = &g_interrupted;
  // The bar ends where the run will: at its distance along the path, or its duration.
  auto bar = std::make_shared<RunProgressBar>(
      scenario.duration, scenario.path.empty() ? scenario.distance : scenario.path.length(), progressOutput(o.quiet, stderr));
  options.progress = [bar](double t, double progress_m, double rtf) { bar->update(t, progress_m, rtf); };
  // News (a limited command) on its own line, clear of the progress bar.
  options.notice = [bar](const std::string& line) { bar->say("leggo run: " + line); };
  experiment::RunResult result;
  try {
    result = experiment::runScenario(scenario, options);
  } catch (const std::exception& e) {
    bar->finish();
    return exitFor("run", e);
  }
  handleStopSignals(false);
  bar->finish();
  for (const auto& note : result.notes) std::fprintf(stderr, "leggo run: %s\n", note.c_str());
  const auto& m = result.metrics;
  std::printf("%s (%s controller): %.2f m along the commanded path (%.2f m straight) in %.1f s (mean %.3f m/s, "
              "commanded %.3f m/s), %.1fx real time, %.0f %% outside mj_step\n",
              scenario.name.c_str(), control::toString(result.mode), m.progress_m, m.distance_m, m.sim_time_s,
              m.mean_speed_mps, m.commanded_speed_mps, m.real_time_factor, 100.0 * m.outside_step_share);
  if (m.path.scored) {
    std::printf("path: %s, %.2f m from its goal after %.1f s of %.2f m; cross-track %.3f m RMS, %.3f m at most\n",
                m.path.goal_reached ? "goal reached" : "goal NOT reached", m.path.goal_error_m,
                m.sim_time_s - scenario.path.start, m.path.length_m, m.path.cross_track_rms_m, m.path.cross_track_max_m);
  }
  std::printf("run folder: %s\n", result.out_dir.c_str());
  if (o.video) {
    if (result.video_error.empty()) {
      std::printf("video: %s/video.mp4 (%d frames)\n", result.out_dir.c_str(), result.video_frames);
    } else {
      std::fprintf(stderr, "leggo run: no video: %s\n", result.video_error.c_str());
    }
  }
  if (result.interrupted) {
    const int signo = g_signal.load();
    if (result.out_dir != result.target) {
      std::fprintf(stderr, "leggo run: interrupted by %s; the complete run already in %s is kept, "
                   "this run's partial results are in %s (marked complete: false)\n",
                   strsignal(signo), result.target.c_str(), result.out_dir.c_str());
    } else {
      std::fprintf(stderr, "leggo run: interrupted by %s; the run folder is marked complete: false\n", strsignal(signo));
    }
    return exitForSignal(signo);
  }
  if (result.fell) {
    std::fprintf(stderr, "leggo run: %s\n", result.fall_message.c_str());
    return kExitFell;
  }
  if (result.stalled) {
    std::fprintf(stderr, "leggo run: %s\n", result.stall_message.c_str());
    return kExitStalled;
  }
  if (m.path.scored && !m.path.goal_reached) {
    std::fprintf(stderr, "leggo run: the path's goal was not reached (%.2f m from it at the end, goal_tolerance %.2f m)\n",
                 m.path.goal_error_m, scenario.path.goal_tolerance);
    return kExitShortOfGoal;
  }
  return kExitOk;
}

}  // namespace

Runner addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one simulated experiment into a run folder");
  cmd->add_option("scenario", o->scenario, "scenario YAML")->required();
  cmd->add_option("--out", o->out, "run folder (default runs/<scenario name>)");
  cmd->add_option("--seed", o->seed, "random seed, overriding the scenario's: the sensor noise, and the plant and "
                  "terrain unless they are named")->check(wholeUpTo(experiment::kMaxSeed));
  cmd->add_option("--plant-seed", o->plant_seed, "the plant's model error draw (masses, springs, friction), "
                  "overriding the scenario's")->check(wholeUpTo(experiment::kMaxSeed));
  cmd->add_option("--terrain-seed", o->terrain_seed, "the terrain's rocks and undulation, overriding the scenario's")
      ->check(wholeUpTo(experiment::kMaxSeed));
  cmd->add_flag("--quiet", o->quiet, "no progress display (the notices and the summary are still printed)");
  cmd->add_flag("--video", o->video, "also render video.mp4 (headless, EGL + ffmpeg)");
  addLogOption(cmd, o->log);
  addModeOption(cmd, o->mode);
  addEstimatorOption(cmd, o->estimator);
  return [o]() { return run(*o); };
}

}  // namespace leggo::app
