// `leggo gait`: the commanded tip trajectories of the Locomotion Engine at the
// 800 Hz control rate, from standing, as CSV (and optionally a plot).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "config_files.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "output_errors.hpp"
#include "shell_quote.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"

namespace leggo::app {
namespace {

constexpr double kControlRate = 800.0;  // Hz, the paper's control loop

struct GaitOptions {
  ConfigFiles files;
  std::string gait = "tripod";
  double vx = 0.0, vy = 0.0, wz = 0.0;
  double frequency = std::nan("");
  int cycles = 3;
  std::string csv, plot;
  bool wide = false;  // one row per tick, columns per leg (for PlotJuggler and the like)
};

int badInput(const std::string& message) {
  std::cerr << "leggo gait: " << message << "\n";
  return kExitBadInput;
}

// The gait's CSV: one row per leg and tick (long), or per tick with columns
// per leg (--wide: the signal as its number, 0 stance, 1 liftoff, 2
// midswing, 3 touchdown; for PlotJuggler and the like).
class GaitCsv {
 public:
  GaitCsv(std::ostream& out, bool wide) : out_(out), wide_(wide) {
    if (wide_) {
      out_ << "t";
      for (const auto leg : model::kLegNames)
        for (const char* c : {"signal", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"}) out_ << ',' << leg << '_' << c;
      out_ << "\n";
    } else {
      out_ << "t,leg,signal,x,y,z,vx,vy,vz,ax,ay,az\n";
    }
  }

  void write(double t, const locomotion::LocomotionOutput& lo) {
    if (wide_) {
      std::snprintf(line_, sizeof line_, "%.6f", t);
      out_ << line_;
      for (const auto& leg : lo.legs) {
        const auto& p = leg.tip.position;
        const auto& v = leg.tip.velocity;
        const auto& a = leg.tip.acceleration;
        std::snprintf(line_, sizeof line_, ",%d,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f",
                      static_cast<int>(leg.signal), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), a.x(), a.y(), a.z());
        out_ << line_;
      }
      out_ << "\n";
      return;
    }
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto& leg = lo.legs[static_cast<std::size_t>(i)];
      const auto& p = leg.tip.position;
      const auto& v = leg.tip.velocity;
      const auto& a = leg.tip.acceleration;
      std::snprintf(line_, sizeof line_, "%.6f,%s,%s,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", t,
                    std::string(model::kLegNames[static_cast<std::size_t>(i)]).c_str(),
                    std::string(gait::toString(leg.signal)).c_str(), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), a.x(),
                    a.y(), a.z());
      out_ << line_;
    }
  }

 private:
  std::ostream& out_;
  bool wide_;
  char line_[320];
};

// What was walked, and what limited it.
void printGaitSummary(const GaitOptions& o, double f, long ticks, const locomotion::CommandLimit& lim) {
  std::printf("gait %s at %.3f Hz, %d cycles, %ld ticks at %.0f Hz -> %s\n", o.gait.c_str(), f, o.cycles, ticks + 1,
              kControlRate, o.csv.c_str());
  std::printf("twist requested (vx %.3f m/s, vy %.3f m/s, wz %.3f rad/s)\n", lim.requested.vx, lim.requested.vy,
              lim.requested.wz);
  if (lim.clamped()) {
    std::printf("twist clamped by %s to (vx %.3f m/s, vy %.3f m/s, wz %.3f rad/s), scale %.3f\n",
                locomotion::toString(lim.limiter), lim.limited.vx, lim.limited.vy, lim.limited.wz, lim.scale);
  }
}

int run(const GaitOptions& o) {
  const Configuration loaded = loadConfiguration(o.files);
  const model::RobotModel& robot = loaded.robot;
  const gait::GaitTable& gaits = loaded.gaits;
  const config::ControllerConfig& controller = loaded.controller;
  if (gaits.find(o.gait) == nullptr) {
    std::string names;
    for (const auto& g : gaits.gaits) names += (names.empty() ? "" : ", ") + g.name;
    return badInput("--gait '" + o.gait + "' is not in the gait table (" + names + ")");
  }
  const auto& lp = controller.locomotion;
  const double f = std::isnan(o.frequency) ? lp.step_frequency : o.frequency;
  if (!(f >= lp.min_frequency && f <= lp.max_frequency)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "--frequency %g Hz is outside the allowed [%g, %g] Hz", f,
                  lp.min_frequency, lp.max_frequency);
    return badInput(msg);
  }
  for (const auto& [name, value] : {std::pair{"--vx", o.vx}, {"--vy", o.vy}, {"--wz", o.wz}}) {
    if (!std::isfinite(value)) return badInput(std::string(name) + " must be a finite number");
  }

  const locomotion::LocomotionModel model(robot, lp, gaits);
  locomotion::LocomotionData data(model, o.gait);
  locomotion::setFrequency(model, data, f);
  locomotion::setTwist(data, {o.vx, o.vy, o.wz});

  std::optional<io::AtomicOutputFile> csv;
  try {
    if (!o.plot.empty()) io::requireReplaceableFile(o.plot, "--plot");
    csv.emplace(o.csv, "--csv");
  } catch (const io::OutputError& e) {
    return exitFor("gait", e);
  }
  GaitCsv rows(csv->stream(), o.wide);
  const double dt = 1.0 / kControlRate;
  const long ticks = std::lround(o.cycles / f * kControlRate);
  locomotion::LocomotionOutput lo;
  locomotion::tick(model, data, 0.0, lo);  // the standing start, t = 0
  rows.write(0.0, lo);
  for (long k = 1; k <= ticks; ++k) {
    locomotion::tick(model, data, dt, lo);
    rows.write(static_cast<double>(k) * dt, lo);
  }
  try {
    csv->commit();
  } catch (const io::OutputError& e) {
    return exitFor("gait", e);
  }

  printGaitSummary(o, f, ticks, lo.limit);

  if (!o.plot.empty()) {
    const std::string script = defaultConfigPath("tools/plot_gait.py");
    const std::string cmd = "/usr/bin/python3 " + shellQuoted(script) + " " + shellQuoted(o.csv) + " " + shellQuoted(o.plot);
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "leggo gait: plotting failed (" << cmd << ")\n";
      return 1;
    }
    std::printf("plot -> %s\n", o.plot.c_str());
  }
  return kExitOk;
}

}  // namespace

Runner addGaitCommand(CLI::App& app) {
  auto o = std::make_shared<GaitOptions>();
  CLI::App* cmd = app.add_subcommand("gait", "commanded tip trajectories of a gait, as CSV");
  cmd->add_option("--gait", o->gait, "gait name from the gait table")->capture_default_str();
  cmd->add_option("--vx", o->vx, "forward velocity, m/s")->required()->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--vy", o->vy, "leftward velocity, m/s")->capture_default_str()->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--wz", o->wz, "yaw rate, rad/s")->capture_default_str()->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--frequency", o->frequency, "step frequency, Hz (default: controller.yaml)")->check(finiteIn(0.0, 100.0));
  cmd->add_option("--cycles", o->cycles, "step cycles to generate")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--csv", o->csv, "output CSV: t,leg,signal,x,y,z,vx,vy,vz,ax,ay,az")->required();
  cmd->add_option("--plot", o->plot, "output PNG: tip paths and gait diagram");
  cmd->add_flag("--wide", o->wide, "CSV with one row per tick and columns per leg (FL_signal, FL_x, ...)");
  cmd->add_option("--robot", o->files.robot, "robot description YAML")->default_str("config/robots/bruce.yaml");
  cmd->add_option("--gaits", o->files.gaits, "gait table YAML")->default_str("config/gaits.yaml");
  cmd->add_option("--controller", o->files.controller, "controller YAML")->default_str("config/controller.yaml");
  return [o]() {
    if (o->wide && !o->plot.empty()) return badInput("--plot reads the long CSV; leave out --wide to plot");
    return run(*o);
  };
}

}  // namespace leggo::app
