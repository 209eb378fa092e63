// `leggo model [--robot FILE] [--json]`: the robot's kinematic capability —
// each leg's tip workspace at stance height and the tripod's kinematic top
// speed — computed from the description, beside the paper's figures.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/model/capability.hpp"

namespace leggo::app {
namespace {

struct ModelOptions {
  std::string robot;
  bool json = false;
};

double percentDiff(double ours, double paper) { return 100.0 * (ours - paper) / paper; }

nlohmann::json toJson(const model::RobotModel& robot, const model::Capability& cap) {
  nlohmann::json out;
  out["robot"] = robot.name;
  out["source"] = robot.source;
  out["valid"] = cap.valid;
  out["stance_height_m"] = robot.stance_height;
  nlohmann::json lengths, ranges, reach;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& ws = cap.workspace[static_cast<std::size_t>(i)];
    const std::string name(model::kLegNames[static_cast<std::size_t>(i)]);
    lengths[name] = ws.length();
    ranges[name] = {ws.x_min, ws.x_max};
    reach[name] = {{"forward_m", ws.reach_forward},
                   {"backward_m", ws.reach_backward},
                   {"limited_by_neighbour", ws.limited_by_neighbour}};
  }
  out["workspace_length_m"] = lengths;
  out["workspace_x_m"] = ranges;
  out["reach_from_foothold"] = reach;
  out["kinematic_top_speed_mps"] = cap.speed.top_speed;
  out["stride_m"] = cap.speed.stride;
  out["step_frequency_at_top_speed_hz"] = cap.speed.step_frequency;
  out["limited_by"] = {
      {"leg", model::kLegNames[static_cast<std::size_t>(cap.speed.limiting_leg)]},
      {"joint", model::kJointNames[static_cast<std::size_t>(cap.speed.limiting_joint)]},
      {"phase", cap.speed.limited_in_swing ? "swing" : "stance"}};
  out["mass_kg"] = {{"total", robot.totalMass()},
                    {"body", robot.body.mass},
                    {"leg", robot.legMass()}};
  out["paper"] = {{"workspace_length_m", robot.paper.workspace_length},
                  {"neighbour_buffer_m", robot.neighbour_buffer},
                  {"kinematic_top_speed_mps", robot.paper.kinematic_top_speed},
                  {"design_speed_mps", robot.paper.design_speed},
                  {"mass_with_battery_kg", robot.mass.with_battery}};
  return out;
}

void printHuman(const model::RobotModel& robot, const model::Capability& cap) {
  std::printf("%s (%s)\n", robot.name.c_str(), robot.source.c_str());
  std::printf("  mass %.2f kg = body %.2f kg + 6 legs x %.2f kg (paper: %.2f kg with battery)\n",
              robot.totalMass(), robot.body.mass, robot.legMass(), robot.mass.with_battery);
  std::printf("\nTip workspace front to aft at stance height (body %.3f m above ground)\n",
              robot.stance_height);
  std::printf("paper: %.2f m per leg, %.2f m kept between neighbours\n",
              robot.paper.workspace_length, robot.neighbour_buffer);
  std::printf("  leg   x_min [m]  x_max [m]  length [m]  reach fwd/back [m]  limited by\n");
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& ws = cap.workspace[static_cast<std::size_t>(i)];
    std::printf("  %-4s  %9.3f  %9.3f  %10.3f  %8.3f / %-7.3f  %s\n",
                std::string(model::kLegNames[static_cast<std::size_t>(i)]).c_str(), ws.x_min,
                ws.x_max, ws.length(), ws.reach_forward, ws.reach_backward,
                ws.limited_by_neighbour ? "neighbour" : "reach/joint limits");
  }
  std::printf("\nKinematic top speed, tripod (duty 0.5, stride %.3f m):\n", cap.speed.stride);
  std::printf("  ours  %.3f m/s at %.3f Hz, limited by %s %s in %s\n", cap.speed.top_speed,
              cap.speed.step_frequency,
              std::string(model::kLegNames[static_cast<std::size_t>(cap.speed.limiting_leg)]).c_str(),
              std::string(model::kJointNames[static_cast<std::size_t>(cap.speed.limiting_joint)]).c_str(),
              cap.speed.limited_in_swing ? "swing" : "stance");
  std::printf("  paper %.3f m/s  (difference %+.1f %%); design speed %.2f m/s\n",
              robot.paper.kinematic_top_speed,
              percentDiff(cap.speed.top_speed, robot.paper.kinematic_top_speed),
              robot.paper.design_speed);
  if (!cap.valid) std::printf("\nwarning: some nominal foothold is unreachable; figures incomplete\n");
}

}  // namespace

Runner addModelCommand(CLI::App& app) {
  auto opts = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand("model", "workspace and kinematic top speed of the robot");
  cmd->add_option("--robot", opts->robot, "robot description YAML")
      ->default_str("config/robots/bruce.yaml");
  cmd->add_flag("--json", opts->json, "print machine-readable JSON");

  return [opts]() {
    const std::string path =
        opts->robot.empty() ? defaultConfigPath("config/robots/bruce.yaml") : opts->robot;
    model::RobotModel robot;
    try {
      robot = config::loadRobot(path);
    } catch (const config::ConfigError& e) {
      std::cerr << "leggo model: " << e.what() << "\n";
      return kExitBadInput;
    }
    const model::Capability cap = model::analyseCapability(robot);
    if (opts->json) {
      std::cout << toJson(robot, cap).dump(2) << "\n";
    } else {
      printHuman(robot, cap);
    }
    return kExitOk;
  };
}

}  // namespace leggo::app
