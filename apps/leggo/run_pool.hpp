#pragma once
// `leggo run` processes, a given number at a time, each with its output in a
// file: what `leggo suite` and `leggo campaign` run locally.

#include <string>
#include <vector>

namespace leggo::app {

struct PooledRun {
  std::string label;              ///< printed with the run's outcome
  std::vector<std::string> args;  ///< after the leggo binary: {"run", SCENARIO, "--out", FOLDER, ...}
  std::string output;             ///< file that gets the run's stdout and stderr
};

/// Runs every one, `jobs` at a time, printing "[k/N] LABEL ok|fell|FAILED"
/// as each ends. Returns each run's exit status (1 when it could not start
/// or was killed by a signal).
std::vector<int> runPool(const std::vector<PooledRun>& runs, int jobs);

/// Cores to use when the user did not say: all of them.
int defaultJobs();

}  // namespace leggo::app
