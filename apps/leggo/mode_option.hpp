#pragma once
// `--mode paper|closed_loop` of `leggo run`, `serve` and `view`: the
// controller's mode for this run, overriding the scenario's and the
// controller file's.

#include <CLI/CLI.hpp>
#include <string>

#include "leggo/sim/scenario.hpp"

namespace leggo::app {

inline void addModeOption(CLI::App* cmd, std::string& mode) {
  cmd->add_option("--mode", mode,
                  "controller mode: paper (the paper's open-loop controller) or closed_loop (default: the "
                  "scenario's, else the controller file's)")
      ->check(CLI::IsMember({"paper", "closed_loop"}));
}

/// Applies a --mode given on the command line (empty: none was; the option
/// has checked the name).
inline void applyMode(const std::string& mode, sim::Scenario& scenario) {
  if (!mode.empty()) scenario.mode = control::controllerModeNamed(mode);
}

}  // namespace leggo::app
