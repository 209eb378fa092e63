#pragma once
// `leggo run` processes, a given number at a time, each with its output in a
// file: what `leggo suite` and `leggo campaign` run locally.
//
// A stop signal to the batch's parent (SIGINT, SIGTERM, SIGHUP, SIGQUIT,
// SIGUSR1, SIGUSR2) starts no further run, is forwarded to every running
// one (each then stops and publishes its folder marked complete: false),
// and is waited out: the parent returns only when every child has ended,
// so no run is left to finish unreported.

#include <string>
#include <vector>

#include "progress_display.hpp"

namespace leggo::app {

struct PooledRun {
  std::string label;              ///< printed with the run's outcome
  std::vector<std::string> args;  ///< after the program: {"run", SCENARIO, "--out", FOLDER, ...}
  std::string output;             ///< file that gets the run's stdout and stderr; empty: this terminal's
  std::string program = {};       ///< what runs (it must answer the stop signals as `leggo run` does); empty: this leggo
};

/// Exit status of a pooled run that was never started (the batch was stopped first).
inline constexpr int kNotStarted = -1;

struct PoolResult {
  std::vector<int> status;  ///< each run's exit status (128 + N if signal N killed it; 1 if it could not start; kNotStarted)
  int signal = 0;           ///< the stop signal that ended the batch early; 0 if none
};

/// Runs every one, `jobs` at a time, printing "[k/N] LABEL ok|fell|FAILED"
/// as each ends (and "interrupted" for those a stop signal ended), with
/// the batch's elapsed time, ETA and pace (progress_display.hpp).
PoolResult runPool(const std::vector<PooledRun>& runs, int jobs, ProgressOutput output);

/// The stop signals runPool forwards, and `leggo run` answers.
const std::vector<int>& stopSignals();

/// Cores to use when the user did not say: all of them.
int defaultJobs();

}  // namespace leggo::app
