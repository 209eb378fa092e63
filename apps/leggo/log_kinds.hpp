#pragma once
// `--log`, on `leggo run` and `leggo campaign` (which hands it to each run):
// which logs a run writes beside its metrics.json.

#include <CLI/CLI.hpp>
#include <sstream>
#include <string>

#include "leggo/experiment/scenario_runner.hpp"

namespace leggo::app {

/// csv, hdf5, mcap, comma-separated (both: csv,hdf5), or none (metrics
/// only: a campaign's hundreds of runs need no logs) into the options' log
/// flags; what is wrong with the text, or "".
inline std::string parseLogKinds(const std::string& text, experiment::RunOptions& options) {
  options.log_csv = options.log_hdf5 = options.log_mcap = false;
  if (text == "none") return "";
  std::stringstream list(text == "both" ? std::string("csv,hdf5") : text);
  const std::string kinds = "(csv, hdf5, mcap, comma-separated; both; or none)";
  for (std::string kind; std::getline(list, kind, ',');) {
    bool* flag = kind == "csv" ? &options.log_csv : kind == "hdf5" ? &options.log_hdf5
               : kind == "mcap" ? &options.log_mcap : nullptr;
    if (flag == nullptr) return "'" + kind + "' is not a log kind " + kinds;
    *flag = true;
  }
  if (text.empty() || text.back() == ',') return "'' is not a log kind " + kinds;
  return "";
}

inline void addLogOption(CLI::App* cmd, std::string& log) {
  cmd->add_option("--log", log, "the logs, one or more of csv (log.csv, which leggo report and plot read), "
                                "hdf5 (log.h5: compressed, one dataset per column with its unit) and mcap "
                                "(log.mcap: ROS 2 messages, for Foxglove and ros2 bag), comma-separated; both: "
                                "csv,hdf5; none: metrics.json only")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            experiment::RunOptions ignored;
            return parseLogKinds(text, ignored);
          },
          "csv|hdf5|mcap[,...]|none"))
      ->capture_default_str();
}

}  // namespace leggo::app
