// leggo: one command line, one subcommand per job (commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_errors.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/nearest_name.hpp"
#include "leggo/io/output_file.hpp"

namespace {

constexpr int kParse = -1;  // answerFirstWord(): nothing answered, parse as usual

// The first word: `help [COMMAND]`, or a command that does not exist (a
// typo) named with the nearest one, before the parser's generic "a
// subcommand is required". Returns the exit status, or kParse.
int answerFirstWord(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return kParse;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  auto known = [&](const std::string& word) {
    for (const auto& n : names)
      if (n == word) return true;
    return false;
  };
  const std::string first = argv[1];
  if (first == "help") {
    app.name("leggo");  // the parser names the program from argv[0] only when it parses
    if (argc > 2 && argv[2][0] != '-') {
      if (!known(argv[2])) {
        std::cerr << "leggo help: no command '" << argv[2] << "'\n";
        return leggo::app::kExitBadInput;
      }
      std::cout << app.get_subcommand(argv[2])->help();
      return leggo::app::kExitOk;
    }
    std::cout << app.help();
    return leggo::app::kExitOk;
  }
  if (known(first)) return kParse;
  const std::string nearest = leggo::config::nearestName(first, names);
  std::cerr << "leggo: no command '" << first << "'" << (nearest.empty() ? "" : "; did you mean '" + nearest + "'?")
            << " (`leggo --help` lists them)\n";
  return leggo::app::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"leggo — locomotion stack and simulator for the hexapod Bruce"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "leggo 0.1.0");

  const leggo::app::Runner model = leggo::app::addModelCommand(app);
  const leggo::app::Runner gait = leggo::app::addGaitCommand(app);
  const leggo::app::Runner bench = leggo::app::addBenchCommand(app);
  const leggo::app::Runner run = leggo::app::addRunCommand(app);
  const leggo::app::Runner report = leggo::app::addReportCommand(app);
  const leggo::app::Runner plot = leggo::app::addPlotCommand(app);
  const leggo::app::Runner suite = leggo::app::addSuiteCommand(app);
  const leggo::app::Runner campaign = leggo::app::addCampaignCommand(app);
  const leggo::app::Runner serve = leggo::app::addServeCommand(app);
  const leggo::app::Runner teleop = leggo::app::addTeleopCommand(app);
  const leggo::app::Runner view = leggo::app::addViewCommand(app);
  const leggo::app::Runner sim_driver = leggo::app::addSimDriverCommand(app);
  const leggo::app::Runner describe = leggo::app::addDescribeCommand(app);

  if (const int rc = answerFirstWord(app, argc, argv); rc >= 0) return rc;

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

  // A command lets its errors through to here, where output_errors.hpp's
  // one mapping gives the message and the exit status; nothing ends in
  // std::terminate.
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    int rc = leggo::app::kExitBadInput;
    if (name == "model") rc = model();
    if (name == "gait") rc = gait();
    if (name == "bench") rc = bench();
    if (name == "run") rc = run();
    if (name == "report") rc = report();
    if (name == "plot") rc = plot();
    if (name == "suite") rc = suite();
    if (name == "campaign") rc = campaign();
    if (name == "serve") rc = serve();
    if (name == "teleop") rc = teleop();
    if (name == "view") rc = view();
    if (name == "sim-driver") rc = sim_driver();
    if (name == "describe") rc = describe();
    return leggo::app::checkStandardOutput(name, rc);
  } catch (const std::exception& e) {
    return leggo::app::exitFor(name, e);
  } catch (...) {
    std::cerr << "leggo " << name << ": unexpected error\n";
    return 1;
  }
}
