#pragma once
// One progress display for `leggo run`, `leggo suite` and `leggo campaign`:
// done / total against what really ends the work, elapsed, ETA and, for a
// batch, runs per minute. On a terminal, a status line redrawn in place
// under the lines of news; elsewhere (a file, a pipe, CI) plain lines with
// the same figures; with --quiet, nothing but failures.

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace leggo::app {

enum class ProgressOutput { Terminal, Lines, Quiet };

/// Terminal when `stream` is one, Lines otherwise, Quiet when asked.
ProgressOutput progressOutput(bool quiet, std::FILE* stream);

/// A batch of runs (runPool's): each run's outcome when it ends.
class BatchProgress {
 public:
  BatchProgress(std::size_t total, ProgressOutput output);
  BatchProgress(const BatchProgress&) = delete;
  BatchProgress& operator=(const BatchProgress&) = delete;
  ~BatchProgress();

  /// A run ended: "[k/N] LABEL outcome" (Quiet: only a FAILED one).
  void ended(const std::string& label, std::string_view outcome);
  /// A message on stderr, clear of the status line.
  void say(const std::string& line);
  /// Terminal: redraw the status line (the clock moves on between runs).
  void refresh();
  bool terminal() const { return output_ == ProgressOutput::Terminal; }

 private:
  double share() const;         // of the runs, ended
  std::string figures() const;  // "elapsed 0:45  ETA 0:45  40.0 runs/min"
  void clearStatus();
  std::size_t total_, done_ = 0;
  ProgressOutput output_;
  std::chrono::steady_clock::time_point start_;
  bool status_shown_ = false;
};

/// One run's bar (`leggo run`), on stderr: simulated time against the
/// duration, path progress against the distance, the real-time factor.
class RunProgressBar {
 public:
  RunProgressBar(double duration_s, double distance_m, ProgressOutput output);
  void update(double t, double progress_m, double real_time_factor);
  /// A message on stderr, clear of the bar.
  void say(const std::string& line);
  /// Off the bar's line, before the run's summary.
  void finish();

 private:
  double duration_, distance_;
  ProgressOutput output_;
  std::chrono::steady_clock::time_point start_;
  int last_tenth_ = 0;  // Lines: the last tenth of the run said
  bool bar_shown_ = false;
};

}  // namespace leggo::app
