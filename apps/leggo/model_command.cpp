// `leggo model [--robot FILE] [--json] [--mjcf OUT] [--urdf OUT]`: the
// robot's kinematic capability — each leg's tip workspace at stance height
// and the tripod's kinematic top speed — computed from the description,
// beside the paper's figures; and the generated MuJoCo model and URDF.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/config/robot_setup.hpp"
#include "leggo/control/controller.hpp"
#include "leggo/io/output_file.hpp"
#include "output_errors.hpp"
#include "leggo/model/capability.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
#include "leggo/sim/model_builder.hpp"
#include "leggo/sim/plant_loader.hpp"

namespace leggo::app {
namespace {

struct ModelOptions {
  std::string robot;
  std::string controller, gaits;  // for the walkable top speed
  bool json = false;
  std::string mjcf, urdf;
};

// Write a generated model beside its target and rename it into place; only
// a regular file (or nothing) is ever replaced.
int exportText(const std::string& path, const std::string& text, const char* option) {
  try {
    io::writeFileAtomically(path, text, option);
  } catch (const io::OutputError& e) {
    return exitFor("model", e);
  }
  return kExitOk;
}

double percentDiff(double ours, double paper) { return 100.0 * (ours - paper) / paper; }

// What the description implies for the paper's overall figures.
struct ImpliedDimensions {
  double stance_length = 0.0;  ///< m, foot to foot front to aft, feet included
  double stance_width = 0.0;   ///< m, foot to foot across
  double overall_height = 0.0; ///< m, ground to the top of the body box
  double body_height = 0.0;    ///< m, body box height
};

ImpliedDimensions impliedDimensions(const model::RobotModel& robot) {
  double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  for (const auto& leg : robot.legs) {
    x_min = std::min(x_min, leg.nominal_foothold.x());
    x_max = std::max(x_max, leg.nominal_foothold.x());
    y_min = std::min(y_min, leg.nominal_foothold.y());
    y_max = std::max(y_max, leg.nominal_foothold.y());
  }
  ImpliedDimensions d;
  d.stance_length = x_max - x_min + 2.0 * robot.foot_radius;
  d.stance_width = y_max - y_min + 2.0 * robot.foot_radius;
  d.overall_height = robot.stance_height + robot.body.box_centre.z() + 0.5 * robot.body.box_size.z();
  d.body_height = robot.body.box_size.z();
  return d;
}

// A linear actuator on a lever: torque = force × arm, so the arm that turns
// the peak force into the joint's peak torque also turns the actuator's linear
// speed into a joint speed, v/r(q), slowest where the arm is longest (the
// envelope, joint_speed_envelope.hpp). The paper's Table III speeds look
// swapped: 0.277 m/s over 25 mm is 11 rad/s, over 35 mm 7.9 rad/s.
struct ActuatorImplied {
  double moment_arm = 0.0;          ///< m, peak torque / peak force (the longest arm)
  double continuous_torque = 0.0;   ///< N·m, continuous force × arm
  double slowest = 0.0;             ///< rad/s, the envelope at mid-range
  double fastest = 0.0;             ///< rad/s, the envelope at the nearer-to-fast limit
};

ActuatorImplied actuatorImplied(const model::RobotModel& robot, const model::JointSpeedEnvelope& envelope,
                                int joint) {
  const auto& j = robot.legs[0].joints[static_cast<std::size_t>(joint)];
  ActuatorImplied a;
  a.moment_arm = j.peak_torque / robot.actuator.peak_force;
  a.continuous_torque = robot.actuator.continuous_force * a.moment_arm;
  a.slowest = envelope.slowest(0, joint);
  a.fastest = envelope.fastest(0, joint);
  return a;
}

// The envelope of the first leg's joints at kEnvelopeSamples angles across
// each range, limits included (every leg's joints are alike here).
constexpr int kEnvelopeSamples = 20;

nlohmann::json envelopeJson(const model::RobotModel& robot, const model::JointSpeedEnvelope& envelope) {
  nlohmann::json out;
  out["leg"] = std::string(model::kLegNames[0]);
  for (int k = 0; k < model::kJointsPerLeg; ++k) {
    const auto& j = robot.legs[0].joints[static_cast<std::size_t>(k)];
    std::vector<double> q, speed;
    for (int n = 0; n < kEnvelopeSamples; ++n) {
      q.push_back(j.min + (j.max - j.min) * n / (kEnvelopeSamples - 1));
      speed.push_back(envelope.maxSpeed(0, k, q.back()));
    }
    out[std::string(model::kJointNames[static_cast<std::size_t>(k)])] = {{"q_rad", q}, {"max_speed_radps", speed}};
  }
  return out;
}

std::string limiterText(const model::SpeedLimit& s) {
  return std::string(model::kLegNames[static_cast<std::size_t>(s.limiting_leg)]) + " " +
         std::string(model::kJointNames[static_cast<std::size_t>(s.limiting_joint)]) + " in " +
         (s.limited_in_swing ? "swing" : "stance");
}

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
  const ImpliedDimensions dims = impliedDimensions(robot);
  out["dimensions_m"] = {
      {"stance_length", {{"ours", dims.stance_length}, {"paper", robot.paper.body_length}}},
      {"stance_width", {{"ours", dims.stance_width}, {"paper", robot.paper.stance_width}}},
      {"body_height", {{"ours", dims.body_height}, {"paper", robot.paper.body_height}}},
      {"overall_height", {{"ours", dims.overall_height}, {"paper", robot.paper.stance_overall_height}}}};
  nlohmann::json joints;
  const model::JointSpeedEnvelope envelope(robot);
  for (int k = 0; k < model::kJointsPerLeg; ++k) {
    const auto& j = robot.legs[0].joints[static_cast<std::size_t>(k)];
    const ActuatorImplied a = actuatorImplied(robot, envelope, k);
    joints[std::string(model::kJointNames[static_cast<std::size_t>(k)])] = {
        {"moment_arm_m", a.moment_arm},
        {"continuous_torque_nm", {{"from_actuator", a.continuous_torque}, {"paper", j.continuous_torque}}},
        {"max_speed_radps", {{"mid_range", a.slowest}, {"at_limit", a.fastest}, {"paper", j.paper_max_speed}}}};
  }
  out["joints_from_actuator"] = joints;
  out["joint_speed_envelope"] = envelopeJson(robot, envelope);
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

// What the command limiter lets each gait walk straight ahead, for the
// closed loop (which picks its step frequency) and the paper's controller
// (at the controller file's frequency): the same workspace and joint-speed
// envelope as the capability above, with the swing's lift and speed_margin.
struct WalkableSpeed {
  std::string gait;
  locomotion::LocomotionModel::TopSpeed closed_loop, paper;
};
std::vector<WalkableSpeed> walkableSpeeds(const config::RobotSetup& setup) {
  std::vector<WalkableSpeed> out;
  std::vector<control::Controller> controllers;
  controllers.reserve(2);
  for (const control::ControllerMode mode : {control::ControllerMode::ClosedLoop, control::ControllerMode::Paper}) {
    control::ControllerParams params = setup.params;
    params.mode = mode;
    controllers.emplace_back(setup.robot, params, setup.gaits, setup.gait);
  }
  const double f = setup.params.locomotion.step_frequency;
  const auto& closed = controllers[0].locomotionModel();
  const auto& paper = controllers[1].locomotionModel();
  for (const gait::GaitSpec& g : setup.gaits.gaits) {
    out.push_back({g.name, closed.walkableTopSpeed(closed.gaitIndex(g.name), f),
                   paper.walkableTopSpeed(paper.gaitIndex(g.name), f)});
  }
  return out;
}

void printHuman(const model::RobotModel& robot, const model::Capability& cap, const std::vector<WalkableSpeed>& walk,
                const std::string& controller_file) {
  std::printf("%s (%s)\n", robot.name.c_str(), robot.source.c_str());
  std::printf("  mass %.2f kg = body %.2f kg + 6 legs x %.2f kg (paper: %.2f kg with battery)\n",
              robot.totalMass(), robot.body.mass, robot.legMass(), robot.mass.with_battery);
  const ImpliedDimensions dims = impliedDimensions(robot);
  std::printf("\nDimensions in the nominal stance     ours     paper\n");
  std::printf("  length, foot to foot [m]          %6.3f   %6.3f (L_B)\n", dims.stance_length,
              robot.paper.body_length);
  std::printf("  width, foot to foot [m]           %6.3f   %6.3f (W_B)\n", dims.stance_width,
              robot.paper.stance_width);
  std::printf("  body height [m]                   %6.3f   %6.3f (H_B)\n", dims.body_height,
              robot.paper.body_height);
  std::printf("  overall height [m]                %6.3f   %6.3f (H_S)\n", dims.overall_height,
              robot.paper.stance_overall_height);

  std::printf("\nJoints from the actuator (%.0f N peak, %.0f N continuous, %.3f m/s)\n",
              robot.actuator.peak_force, robot.actuator.continuous_force,
              robot.actuator.max_linear_speed);
  std::printf("  joint  arm [mm]  continuous [N·m] ours/paper  max speed [rad/s] mid-range..limit / paper\n");
  const model::JointSpeedEnvelope envelope(robot);
  for (int k = 0; k < model::kJointsPerLeg; ++k) {
    const auto& j = robot.legs[0].joints[static_cast<std::size_t>(k)];
    const ActuatorImplied a = actuatorImplied(robot, envelope, k);
    std::printf("  %-5s  %8.1f  %12.1f / %-12.1f  %9.2f..%-5.2f / %.2f\n",
                std::string(model::kJointNames[static_cast<std::size_t>(k)]).c_str(),
                1000.0 * a.moment_arm, a.continuous_torque, j.continuous_torque, a.slowest, a.fastest,
                j.paper_max_speed);
  }
  std::printf("  (the joints' speed limit is the actuator's, v/r(q), slowest at mid-range where the arm is\n"
              "   longest; Table III's speeds, compared only, read as the femur's swapped with the coxa's and tibia's)\n");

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
  std::printf("  ours  %.3f m/s at %.3f Hz, limited by %s\n", cap.speed.top_speed,
              cap.speed.step_frequency, limiterText(cap.speed).c_str());
  std::printf("  paper %.3f m/s  (difference %+.1f %%); design speed %.2f m/s\n",
              robot.paper.kinematic_top_speed,
              percentDiff(cap.speed.top_speed, robot.paper.kinematic_top_speed),
              robot.paper.design_speed);
  std::printf("\nWalkable top speed straight ahead: what the command limiter allows (%s)\n"
              "  gait      closed loop (its best frequency)   paper's controller (at its frequency)\n",
              controller_file.c_str());
  for (const WalkableSpeed& w : walk)
    std::printf("  %-8s  %6.3f m/s at %5.3f Hz              %6.3f m/s at %5.3f Hz\n", w.gait.c_str(),
                w.closed_loop.speed, w.closed_loop.frequency, w.paper.speed, w.paper.frequency);
  std::printf("  (the kinematic top speed above counts the stride alone; the limiter adds the swing's lift to the\n"
              "   joints' speeds and keeps locomotion.speed_margin of the envelope: models-and-gaits guide)\n");
  if (!cap.valid) std::printf("\nwarning: some nominal foothold is unreachable; figures incomplete\n");
}

}  // namespace

Runner addModelCommand(CLI::App& app) {
  auto opts = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand("model", "workspace and kinematic top speed of the robot");
  cmd->add_option("--robot", opts->robot, "robot description YAML")
      ->default_str("config/robots/bruce.yaml");
  cmd->add_option("--controller", opts->controller, "controller file, for the walkable top speed")
      ->default_str("config/controller.yaml");
  cmd->add_option("--gaits", opts->gaits, "gait table, for the walkable top speed")->default_str("config/gaits.yaml");
  cmd->add_flag("--json", opts->json, "print machine-readable JSON");
  cmd->add_option("--mjcf", opts->mjcf, "write the MuJoCo model (MJCF, flat ground) to this file");
  cmd->add_option("--urdf", opts->urdf, "write a URDF of the robot to this file");

  return [opts]() {
    const std::string path = fileOrDefault(opts->robot, "config/robots/bruce.yaml");
    const model::RobotModel robot = config::loadRobot(path);
    if (!opts->mjcf.empty()) {
      // With the default (realistic) plant's physics and friction, as `leggo run` simulates it.
      sim::ModelOptions options;
      sim::applyPlant(sim::loadPlantProfile(sim::defaultPlantProfilePath()), options);
      options.standalone = true;  // motors, joint sensors, a standing keyframe: usable in MuJoCo's own tools
      const std::string mjcf = sim::buildMjcf(robot, sim::TerrainSpec{}, sim::Heightfield{}, options);
      if (const int rc = exportText(opts->mjcf, mjcf, "--mjcf"); rc != kExitOk) return rc;
      std::printf("wrote %s: MJCF of %s on flat ground, %d torque motors, joint and IMU sensors, keyframe 'stand'\n",
                  opts->mjcf.c_str(), robot.name.c_str(), 3 * model::kNumLegs);
    }
    if (!opts->urdf.empty()) {
      if (const int rc = exportText(opts->urdf, config::buildUrdf(robot), "--urdf"); rc != kExitOk) return rc;
      std::printf("wrote %s: URDF of %s (base_link, %d revolute *_joint joints, the leg tips and the imu frame)\n",
                  opts->urdf.c_str(), robot.name.c_str(), 3 * model::kNumLegs);
    }
    // An export prints what it wrote; the capability table is `leggo model` alone (or with --json).
    if ((!opts->mjcf.empty() || !opts->urdf.empty()) && !opts->json) return kExitOk;
    const model::Capability cap = model::analyseCapability(robot);
    config::RobotFiles files;
    files.robot = path;
    files.controller = fileOrDefault(opts->controller, "config/controller.yaml");
    files.gaits = fileOrDefault(opts->gaits, "config/gaits.yaml");
    const std::vector<WalkableSpeed> walk = walkableSpeeds(config::loadRobotSetup(files));
    if (opts->json) {
      nlohmann::json out = toJson(robot, cap);
      for (const WalkableSpeed& w : walk) {
        out["walkable_top_speed"][w.gait] = {
            {"closed_loop", {{"speed_mps", w.closed_loop.speed}, {"frequency_hz", w.closed_loop.frequency}}},
            {"paper", {{"speed_mps", w.paper.speed}, {"frequency_hz", w.paper.frequency}}}};
      }
      std::cout << out.dump(2) << "\n";
    } else {
      printHuman(robot, cap, walk, files.controller);
    }
    return kExitOk;
  };
}

}  // namespace leggo::app
