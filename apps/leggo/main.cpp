// leggo: one command line, one subcommand per job (DESIGN.md, "The command line").
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  CLI::App app{"leggo — locomotion stack and simulator for the hexapod Bruce"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "leggo 0.1.0");

  const leggo::app::Runner model = leggo::app::addModelCommand(app);
  const leggo::app::Runner gait = leggo::app::addGaitCommand(app);
  const leggo::app::Runner bench = leggo::app::addBenchCommand(app);
  const leggo::app::Runner run = leggo::app::addRunCommand(app);
  const leggo::app::Runner report = leggo::app::addReportCommand(app);
  const leggo::app::Runner suite = leggo::app::addSuiteCommand(app);
  const leggo::app::Runner serve = leggo::app::addServeCommand(app);
  const leggo::app::Runner teleop = leggo::app::addTeleopCommand(app);
  const leggo::app::Runner view = leggo::app::addViewCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage
    return leggo::app::kExitBadInput;
  }

  if (app.got_subcommand("model")) return model();
  if (app.got_subcommand("gait")) return gait();
  if (app.got_subcommand("bench")) return bench();
  if (app.got_subcommand("run")) return run();
  if (app.got_subcommand("report")) return report();
  if (app.got_subcommand("suite")) return suite();
  if (app.got_subcommand("serve")) return serve();
  if (app.got_subcommand("teleop")) return teleop();
  if (app.got_subcommand("view")) return view();
  return leggo::app::kExitBadInput;
}
