// `leggo run SCENARIO [--out DIR] [--seed N] [--video]`: one simulated
// experiment, headless, into a run folder (log.csv, metrics.json,
// scenario.yaml, and video.mp4 with --video).
// Exit status: 0 complete, 2 bad input, 3 the robot fell, 130 interrupted.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/sim/scenario_runner.hpp"

namespace leggo::app {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void onSigint(int) { g_interrupted.store(true); }

struct RunCliOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  bool video = false;
};

int run(const RunCliOptions& o) {
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(o.scenario);
  } catch (const config::ConfigError& e) {
    std::cerr << "leggo run: " << e.what() << "\n";
    return kExitBadInput;
  }
  sim::RunOptions options;
  options.out_dir = o.out.empty() ? "runs/" + scenario.name : o.out;
  options.seed = o.seed;
  options.video = o.video;
  options.stop = &g_interrupted;
  const bool terminal = isatty(fileno(stderr)) != 0;
  const double expected = scenario.duration;
  if (terminal) {
    options.progress = [expected](double t, double x, double rtf) {
      const int width = 30;
      const int filled = static_cast<int>(width * std::min(1.0, t / expected));
      std::fprintf(stderr, "\r[%.*s%*s] t %6.1f / %.0f s  x %6.2f m  %5.1fx real time", filled,
                   "##############################", width - filled, "", t, expected, x, rtf);
      std::fflush(stderr);
    };
  }
  std::signal(SIGINT, onSigint);
  sim::RunResult result;
  try {
    result = sim::runScenario(scenario, options);
  } catch (const config::ConfigError& e) {
    std::cerr << (terminal ? "\n" : "") << "leggo run: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << (terminal ? "\n" : "") << "leggo run: " << e.what() << "\n";
    return 1;
  }
  std::signal(SIGINT, SIG_DFL);
  if (terminal) std::fprintf(stderr, "\n");
  const auto& m = result.metrics;
  std::printf("%s: %.2f m in %.1f s (mean %.3f m/s, commanded %.3f m/s), %.1fx real time, %.0f %% outside mj_step\n",
              scenario.name.c_str(), m.distance_m, m.sim_time_s, m.mean_speed_mps, m.commanded_speed_mps,
              m.real_time_factor, 100.0 * m.outside_step_share);
  std::printf("run folder: %s\n", result.out_dir.c_str());
  if (o.video) {
    if (result.video_error.empty()) {
      std::printf("video: %s/video.mp4 (%d frames)\n", result.out_dir.c_str(), result.video_frames);
    } else {
      std::fprintf(stderr, "leggo run: no video: %s\n", result.video_error.c_str());
    }
  }
  if (result.interrupted) {
    std::fprintf(stderr, "leggo run: interrupted; the run folder is marked complete: false\n");
    return 130;
  }
  if (result.fell) {
    std::fprintf(stderr, "leggo run: %s\n", result.fall_message.c_str());
    return kExitFell;
  }
  return kExitOk;
}

}  // namespace

Runner addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one simulated experiment into a run folder");
  cmd->add_option("scenario", o->scenario, "scenario YAML")->required();
  cmd->add_option("--out", o->out, "run folder (default runs/<scenario name>)");
  cmd->add_option("--seed", o->seed, "random seed, overriding the scenario's");
  cmd->add_flag("--video", o->video, "also render video.mp4 (headless, EGL + ffmpeg)");
  return [o]() { return run(*o); };
}

}  // namespace leggo::app
