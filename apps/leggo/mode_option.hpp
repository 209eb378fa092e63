#pragma once
// `--mode paper|closed_loop` of `leggo run`, `serve` and `view`: the
// controller's mode for this run, overriding the scenario's and the
// controller file's; and `leggo run`'s `--estimator`, alike.

#include <CLI/CLI.hpp>
#include <string>

#include "leggo/experiment/scenario.hpp"

namespace leggo::app {

inline void addModeOption(CLI::App* cmd, std::string& mode) {
  cmd->add_option("--mode", mode,
                  "controller mode: paper (the paper's open-loop controller) or closed_loop (default: the "
                  "scenario's, else the controller file's)")
      ->check(CLI::IsMember({"paper", "closed_loop"}));
}

/// Applies a --mode given on the command line (empty: none was; the option
/// has checked the name).
inline void applyMode(const std::string& mode, experiment::Scenario& scenario) {
  if (!mode.empty()) scenario.mode = control::controllerModeNamed(mode);
}

/// `--estimator linear_kf|invariant_ekf`: the state estimator's filter for
/// this run, overriding the scenario's and the controller file's.
inline void addEstimatorOption(CLI::App* cmd, std::string& filter) {
  cmd->add_option("--estimator", filter,
                  "state estimator: linear_kf or invariant_ekf (default: the scenario's, else the controller file's)")
      ->check(CLI::IsMember({"linear_kf", "invariant_ekf"}));
}

inline void applyEstimator(const std::string& filter, experiment::Scenario& scenario) {
  if (!filter.empty()) scenario.estimator = control::estimatorFilterNamed(filter);
}

}  // namespace leggo::app
