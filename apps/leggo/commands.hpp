#pragma once
// One file per subcommand; each registers its options on the CLI11 app and
// returns the process exit status when run (see exit_codes.hpp).

#include <CLI/CLI.hpp>
#include <functional>

namespace leggo::app {

using Runner = std::function<int()>;

Runner addModelCommand(CLI::App& app);
Runner addGaitCommand(CLI::App& app);
Runner addBenchCommand(CLI::App& app);
Runner addRunCommand(CLI::App& app);
Runner addReportCommand(CLI::App& app);
Runner addPlotCommand(CLI::App& app);
Runner addSuiteCommand(CLI::App& app);
Runner addCampaignCommand(CLI::App& app);
Runner addServeCommand(CLI::App& app);
Runner addTeleopCommand(CLI::App& app);
Runner addViewCommand(CLI::App& app);
Runner addSimDriverCommand(CLI::App& app);
Runner addDescribeCommand(CLI::App& app);

}  // namespace leggo::app
