#pragma once
// Runs a scenario headless — controller at the control rate, MuJoCo at an
// integer number of physics steps per control period — and writes the run
// folder: log.csv, metrics.json, scenario.yaml (and video.mp4 on request).
// The folder is staged beside its target and published at the end by
// io::RunFolder, which never replaces anything but leggo's own run folders
// and never a complete run by an interrupted one; an interrupted run still
// leaves a valid folder, marked complete: false. Deterministic: a scenario
// and seed give byte-identical logs (metrics.json's wall-clock fields aside).

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "leggo/experiment/metrics.hpp"
#include "leggo/experiment/scenario.hpp"

namespace leggo::experiment {

struct RunOptions {
  std::string out_dir;                       ///< the run folder
  std::optional<std::uint64_t> seed;         ///< overrides the scenario's
  std::optional<std::uint64_t> plant_seed;   ///< overrides the scenario's (absent there too: the seed)
  std::optional<std::uint64_t> terrain_seed; ///< overrides the scenario's (absent there too: the seed)
  const std::atomic<bool>* stop = nullptr;   ///< set (e.g. by SIGINT) to end the run early
  bool video = false;                        ///< also render video.mp4 (slows the run)
  bool log_csv = true;                       ///< write log.csv
  bool log_hdf5 = false;                     ///< write log.h5 (hdf5_log.hpp)
  bool log_mcap = false;                     ///< write log.mcap (mcap_log.hpp)
  /// Called about four times a second of wall time: (sim time s, progress
  /// along the commanded path m, real-time factor).
  std::function<void(double, double, double)> progress;
  /// Called with a line of news: when the command starts or stops being
  /// limited by the workspace or the joint speeds, and to what.
  std::function<void(const std::string&)> notice;
};

struct RunResult {
  Metrics metrics;
  control::ControllerMode mode = control::ControllerMode::Paper;  ///< the controller's, as run
  bool fell = false;
  std::string fall_message;  ///< when and how
  bool interrupted = false;
  bool stalled = false;       ///< no progress along the commanded path for the scenario's stall_after
  std::string stall_message;  ///< when, and how far it had come
  /// Progress reached the scenario's distance (a run with no distance: it
  /// ran its duration without falling or stalling); and when.
  bool target_reached = false;
  double time_to_target = -1.0;  ///< s; < 0: not reached
  std::string target;              ///< the run folder asked for, normalised (no trailing slash)
  std::string out_dir;             ///< where the run is: the target, or <target>.partial (see RunFolder)
  std::vector<std::string> notes;  ///< what preparing the folder repaired or removed
  int video_frames = 0;
  std::string video_error;  ///< why no video was made, when one was asked for
};

/// Throws io::OutputRefused (before any simulation) when the run folder may
/// not be used, config::ConfigError for bad configuration files, SimError for
/// a model MuJoCo rejects, io::OutputError when the run cannot be written
/// (a full disk: nothing is published, the target is unchanged).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace leggo::experiment
