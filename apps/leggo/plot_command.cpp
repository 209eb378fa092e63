// `leggo plot RUN [COLUMN...]`: figures of one run folder, by
// tools/plot.py (matplotlib, as the report). Without columns, the standard
// figures: the path over the terrain's height map, joint angles against
// their limits, joint speeds against the actuators' envelope, foot forces
// (truth and estimate), the state estimate against the truth, the SEA
// torques against the commands. With columns, those columns against time.
//
// What only the robot and the terrain know is worked out here and handed
// to the script in a context file: the ground height under the path (the
// simulator's own groundHeight, on the run's terrain and seeds), each
// joint's limits and ratings, and its speed envelope ω_max(q).
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
#include "leggo/sim/simulator.hpp"
#include "output_errors.hpp"
#include "shell_quote.hpp"

namespace leggo::app {
namespace {
namespace fs = std::filesystem;

struct PlotOptions {
  std::string run;
  std::vector<std::string> columns;
  std::string out;  // default RUN/plots
  double since = 0.0, until = std::numeric_limits<double>::infinity();
  std::string format = "png";
};

struct Box {
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
};

// The body's (x, y) extent over the run, from log.csv's body_x and body_y.
Box pathBox(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  if (!std::getline(in, line)) throw config::ConfigError(log.string(), 1, "", "an empty log");
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw config::ConfigError(log.string(), 1, name, "the log has no such column");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ix = column("body_x"), iy = column("body_y");
  Box box;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    cells.clear();
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() <= std::max(ix, iy)) continue;
    const double x = std::strtod(cells[ix].c_str(), nullptr), y = std::strtod(cells[iy].c_str(), nullptr);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    box.x_lo = std::min(box.x_lo, x), box.x_hi = std::max(box.x_hi, x);
    box.y_lo = std::min(box.y_lo, y), box.y_hi = std::max(box.y_hi, y);
  }
  if (box.x_lo > box.x_hi) throw config::ConfigError(log.string(), 2, "body_x", "no rows with a body position");
  return box;
}

std::uint64_t seedOf(const nlohmann::json& metrics, const char* key, std::uint64_t otherwise) {
  return metrics.contains(key) && metrics[key].is_number_unsigned() ? metrics[key].get<std::uint64_t>() : otherwise;
}

// The ground under the path and a metre around it, on at most 300 × 300 cells.
nlohmann::json terrainGrid(const experiment::Scenario& scenario, experiment::ScenarioSetup setup,
                           const nlohmann::json& metrics, const Box& box) {
  experiment::setSeeds(setup.sim, scenario, seedOf(metrics, "seed", scenario.seed),
                       seedOf(metrics, "plant_seed", scenario.seed), seedOf(metrics, "terrain_seed", scenario.seed));
  const sim::Simulator sim(setup.robot, scenario.terrain, setup.sim);
  const double margin = 1.0;  // m around the path
  const double x0 = box.x_lo - margin, y0 = box.y_lo - margin;
  const double span = std::max(box.x_hi - box.x_lo, box.y_hi - box.y_lo) + 2 * margin;
  const double cell = std::max(0.02, span / 300.0);  // m; 2 cm resolves the rocks
  const int nx = static_cast<int>(std::ceil((box.x_hi - box.x_lo + 2 * margin) / cell)) + 1;
  const int ny = static_cast<int>(std::ceil((box.y_hi - box.y_lo + 2 * margin) / cell)) + 1;
  std::vector<double> z;
  z.reserve(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) z.push_back(sim.groundHeight(x0 + i * cell, y0 + j * cell));
  return {{"x0", x0}, {"y0", y0}, {"cell", cell}, {"nx", nx}, {"ny", ny}, {"z", z}};
}

// Each joint's limits, ratings and speed envelope, per leg.
nlohmann::json jointContext(const model::RobotModel& robot) {
  const model::JointSpeedEnvelope envelope(robot);
  static const char* kJoint[] = {"coxa", "femur", "tibia"};
  nlohmann::json legs = nlohmann::json::array();
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    nlohmann::json joints;
    for (int k = 0; k < model::kJointsPerLeg; ++k) {
      const auto& j = robot.legs[static_cast<std::size_t>(leg)].joints[static_cast<std::size_t>(k)];
      std::vector<double> q, speed;
      for (int s = 0; s <= 40; ++s) {
        q.push_back(j.min + (j.max - j.min) * s / 40.0);
        speed.push_back(envelope.maxSpeed(leg, k, q.back()));
      }
      joints[kJoint[k]] = {{"min", j.min}, {"max", j.max}, {"peak_torque", j.peak_torque},
                           {"continuous_torque", j.continuous_torque}, {"envelope_q", q}, {"envelope_speed", speed}};
    }
    legs.push_back({{"name", std::string(model::kLegNames[static_cast<std::size_t>(leg)])}, {"joints", joints}});
  }
  return legs;
}

int plot(const PlotOptions& o) {
  const fs::path run(o.run);
  std::error_code ec;
  if (!fs::exists(run / "metrics.json", ec)) {
    std::cerr << "leggo plot: " << o.run << " is not a run folder (no metrics.json)\n";
    return kExitBadInput;
  }
  if (!fs::exists(run / "log.csv", ec)) {
    std::cerr << "leggo plot: " << o.run << " has no log.csv (leggo plot reads the CSV log: run it with --log csv "
              << "or --log both)\n";
    return kExitBadInput;
  }
  if (!(o.until > o.since)) {
    std::cerr << "leggo plot: --until " << o.until << " must be after --since " << o.since << "\n";
    return kExitBadInput;
  }
  const fs::path out = o.out.empty() ? run / "plots" : fs::path(o.out);
  const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(run / "metrics.json"), nullptr, false);
  const experiment::Scenario scenario = experiment::loadScenario((run / "scenario.yaml").string());
  nlohmann::json context;
  if (o.columns.empty()) {
    const experiment::ScenarioSetup setup = experiment::loadScenarioSetup(scenario);
    context["terrain"] = terrainGrid(scenario, setup, metrics, pathBox(run / "log.csv"));
    context["legs"] = jointContext(setup.robot);
  }
  io::claimOutputFolder(out, "--out");
  const fs::path context_file = out / ".plot_context.json";
  io::writeFileAtomically(context_file, context.dump(), "the plot's context");
  std::string cmd = "/usr/bin/python3 " + shellQuoted(defaultConfigPath("tools/plot.py")) + " " + shellQuoted(o.run) +
                    " --out " + shellQuoted(out.string()) + " --context " + shellQuoted(context_file.string()) +
                    " --format " + shellQuoted(o.format) + " --since " + std::to_string(o.since);
  if (std::isfinite(o.until)) cmd += " --until " + std::to_string(o.until);
  for (const std::string& c : o.columns) cmd += " " + shellQuoted(c);
  const int status = std::system(cmd.c_str());
  fs::remove(context_file, ec);
  if (status != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 2) return kExitBadInput;  // it named what was wrong
    std::cerr << "leggo plot: the plotting tool failed (" << cmd << ")\n";
    return 1;
  }
  return kExitOk;
}

}  // namespace

Runner addPlotCommand(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "figures of a run folder: the standard ones, or any log columns");
  cmd->add_option("run", o->run, "run folder (leggo run --out)")->required();
  cmd->add_option("columns", o->columns, "log columns to plot against time (default: the standard figures)");
  cmd->add_option("--out", o->out, "folder for the figures (default RUN/plots)");
  cmd->add_option("--since", o->since, "from this time, s")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--until", o->until, "up to this time, s")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--format", o->format, "png, svg or both")->check(CLI::IsMember({"png", "svg", "both"}))
      ->capture_default_str();
  return [o]() { return plot(*o); };
}

}  // namespace leggo::app
