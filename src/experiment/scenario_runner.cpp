#include "leggo/experiment/scenario_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "leggo/control/controller.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/model/heading.hpp"
#include "leggo/experiment/fall_detector.hpp"
#include "leggo/experiment/fault_report.hpp"
#include "leggo/experiment/path_progress.hpp"
#include "leggo/sim/mujoco_warnings.hpp"
#include "leggo/experiment/run_recorder.hpp"
#include "leggo/sim/simulator.hpp"
#include "leggo/experiment/run_observers.hpp"
#include "leggo/experiment/seed_sets.hpp"

namespace leggo::experiment {
namespace {

namespace fs = std::filesystem;

// What this run's plant was: the profile, and what the seed drew.
nlohmann::json plantJson(const sim::PlantProfile& profile, const sim::Simulator& sim) {
  const sim::PlantDraw& d = sim.plantDraw();
  nlohmann::json j;
  j["profile"] = profile.name;
  j["source"] = profile.source;
  j["body_mass_scale"] = d.body_mass_scale;
  j["com_offset_m"] = {d.com_offset.x(), d.com_offset.y(), d.com_offset.z()};
  j["body_inertia_scale"] = d.body_inertia_scale;
  j["link_mass_scale"] = d.link_mass_scale;
  j["link_inertia_scale"] = d.link_inertia_scale;
  j["spring_scale"] = d.spring_scale;
  j["joint_friction_scale"] = d.joint_friction_scale;
  j["ground_friction"] = sim.groundFriction();
  return j;
}

// The run's controller and plant, built from the scenario.
struct RunPlant {
  RunPlant(const Scenario& scenario, const RunOptions& options)
      : setup(loadScenarioSetup(scenario)),
        controller(setup.robot, setup.params, setup.gaits, scenario.gait),
        sim_options(seeded(setup.sim, scenario, options)),
        sim(setup.robot, scenario.terrain, sim_options) {
    sim.reset(controller.standingPosture());
    sim.setFaults(scenario.faults);
  }
  static sim::SimOptions seeded(sim::SimOptions o, const Scenario& scenario, const RunOptions& options) {
    setSeeds(o, scenario, options.seed, options.plant_seed, options.terrain_seed);
    return o;
  }

  const ScenarioSetup setup;
  control::Controller controller;
  const sim::SimOptions sim_options;
  sim::Simulator sim;
};

// The body's pose in the world now, as MuJoCo has it: (x, y, yaw).
Eigen::Vector3d worldPose(const sim::Simulator& sim) {
  const sim::GroundTruth truth = sim.truth();
  return {truth.position.x(), truth.position.y(), model::headingOf(truth.orientation)};
}

// Hands the scenario's path to the controller, in the map frame: the map is
// the world, the robot placed where the scenario says (its initial pose,
// known exactly, unless localization has set it already).
void startPath(const Scenario& scenario, RunPlant& p) {
  if (!p.controller.localizer().localized) p.controller.setMapPose(worldPose(p.sim), Eigen::Matrix3d::Zero());
  // The scenario's loader has checked what setPath checks.
  const control::PathError error =
      p.controller.setPath(scenario.path.points, scenario.path.speed, scenario.path.goal_tolerance);
  if (error != control::PathError::None) {
    throw config::ConfigError(scenario.source, config::lineOfKey(scenario.source, "path"), "path",
                              control::describe(error));
  }
}

// The SLAM payload's newest pose, once, as a correction with the covariance
// its noise gives (at least a millimetre and a milliradian: no SLAM reports
// a perfect pose, and the fusion refuses one).
void correctFromSlam(RunPlant& p, double now, double& last_stamp) {
  const sim::SlamPose& pose = p.sim.slamPose();
  if (!pose.valid || pose.stamp <= last_stamp) return;
  last_stamp = pose.stamp;
  const sim::SlamSpec& spec = p.sim_options.plant.slam;
  const double sp = std::max(spec.position_noise, 1e-3), sy = std::max(spec.yaw_noise, 1e-3);
  control::PoseCorrection c;
  c.stamp = pose.stamp;
  c.x = pose.position.x();
  c.y = pose.position.y();
  c.yaw = pose.yaw;
  c.covariance = Eigen::Vector3d(sp * sp, sp * sp, sy * sy).asDiagonal();
  p.controller.correctPose(c, now);
}

// The loop: command, control, push, step, record, observe; until the
// duration, the distance, a fall, a stop request or a log that cannot be
// kept. Returns its wall time, s.
double simulate(const Scenario& scenario, const RunOptions& options, RunPlant& p, RunRecorder& recorder,
                const std::vector<RunObserver*>& observers, RunResult& result) {
  const FallDetector falls(scenario.fall_height, scenario.fall_tilt);
  plant::JointCommand command;
  const long max_ticks = std::lround(scenario.duration / p.controller.period());
  const auto loop_start = std::chrono::steady_clock::now();
  const Eigen::Vector2d start_xy = p.sim.truth().position.head<2>();
  const auto all_ok = [&] {
    return std::all_of(observers.begin(), observers.end(), [](const RunObserver* o) { return o->ok(); });
  };
  bool path_started = false;
  const bool localizing = p.setup.params.localization.enabled;
  double last_slam_stamp = -1.0;
  for (long k = 0; k < max_ticks; ++k) {
    if (options.stop != nullptr && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    if (!all_ok()) break;  // a full disk: no point simulating what cannot be kept
    const double t = p.sim.time();
    if (!scenario.path.empty() && !path_started && t >= scenario.path.start && p.controller.estimate().valid) {
      startPath(scenario, p);
      path_started = true;
    }
    const plant::PlantState& sensed = p.sim.sense();
    if (p.sim.heightScanFresh()) p.controller.setHeightScan(p.sim.heightScan(), sensed.time);
    if (localizing) {
      // The robot starts where the scenario placed it, in the SLAM's map (the world's at the start).
      if (!p.controller.localizer().localized && p.controller.estimate().valid) {
        p.controller.setMapPose(worldPose(p.sim), Eigen::Matrix3d::Zero());
      }
      correctFromSlam(p, sensed.time, last_slam_stamp);
    }
    const trajectory::Twist commanded = scenario.commandAt(t);
    p.controller.tick(sensed, commanded, command);
    // What was walked: the command, or the twist the path follower asked.
    const trajectory::Twist twist = path_started ? p.controller.path().twist : commanded;
    p.sim.setBodyForce(scenario.pushAt(t));
    p.sim.step(command);
    const sim::GroundTruth truth = p.sim.truth();
    const RunRow& row = recorder.record(twist, sensed, command, p.controller, p.sim, truth);
    const TickView view{row, truth, p.controller, p.sim};
    for (RunObserver* o : observers) o->observe(view);
    const double travelled = (truth.position.head<2>() - start_xy).norm();
    if (auto fall = falls.check(row.t, truth, p.sim.groundHeight(truth.position.x(), truth.position.y()), travelled)) {
      result.fell = true;
      result.fall_message = *fall;
      break;
    }
    const PathProgress& progress = recorder.progress();  // fed by record() above
    if (path_started && p.controller.path().arrived) {  // as the robot's own estimate has it
      result.target_reached = true;
      result.time_to_target = row.t;
      break;
    }
    if (scenario.distance > 0.0 && progress.progress() >= scenario.distance) {
      result.target_reached = true;
      result.time_to_target = row.t;
      break;
    }
    if (progress.stalled()) {
      result.stalled = true;
      char msg[200];
      std::snprintf(msg, sizeof msg, "stalled at %.2f s: %.2f m along the commanded path of %.2f m so far, no progress "
                    "for the last %.1f s it was asked to move (stall_after)", row.t, progress.progress(),
                    progress.commanded(), progress.movingSinceProgress());
      result.stall_message = msg;
      break;
    }
  }
  // A run without a distance or a path reaches its target by running its duration.
  if (scenario.distance <= 0.0 && scenario.path.empty() && !result.fell && !result.stalled && !result.interrupted &&
      all_ok()) {
    result.target_reached = true;
    result.time_to_target = p.sim.time();
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
}

// What became of the pose corrections, by kind.
nlohmann::json localizationJson(const control::MapLocalizerData& localizer) {
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t i = 0; i < control::kCorrectionResults; ++i) {
    const auto result = static_cast<control::CorrectionResult>(i);
    if (result != control::CorrectionResult::Disabled) counts[std::string(control::toString(result))] = localizer.counts[i];
  }
  return {{"corrections", counts}, {"last_innovation_m", localizer.last_innovation}};
}

// metrics.json's record of the run beside its metrics: scenario, seed,
// controller, plant, fall, faults, MuJoCo's warnings, the video.
nlohmann::json runJson(const Scenario& scenario, const RunOptions& options, const RunPlant& p,
                       const FaultReport& faults, const RunResult& result) {
  nlohmann::json json = toJson(result.metrics);
  json["scenario"] = scenario.name;
  json["seed"] = p.sim_options.seed;
  json["plant_seed"] = p.sim_options.plant_seed;
  json["terrain_seed"] = p.sim_options.terrain_seed;
  // CONTRIBUTING.md: tune on development seeds, measure acceptance on evaluation seeds.
  json["seed_set"] = seedSet({p.sim_options.seed, p.sim_options.plant_seed, p.sim_options.terrain_seed});
  json["controller_mode"] = control::toString(p.setup.params.mode);
  json["state_estimator_filter"] = control::toString(p.setup.params.estimator.filter);
  json["plant"] = plantJson(p.sim_options.plant, p.sim);
  if (result.fell) json["fall"] = result.fall_message;
  json["stalled"] = result.stalled;
  if (result.stalled) json["stall"] = result.stall_message;
  json["target_reached"] = result.target_reached;
  json["time_to_target_s"] = result.time_to_target >= 0.0 ? nlohmann::json(result.time_to_target) : nlohmann::json();
  const nlohmann::json fault_json = faults.finish(p.controller.health(), result.fell);
  json["faults"] = fault_json["faults"];
  json["false_alarms"] = fault_json["false_alarms"];
  if (p.setup.params.localization.enabled) json["localization"] = localizationJson(p.controller.localizer());
  const sim::MujocoWarnings warnings = sim::mujocoWarnings();
  json["mujoco_warnings"] = {{"count", warnings.count}, {"first", warnings.first}};
  if (options.video) {
    json["video"] = result.video_error.empty();
    if (!result.video_error.empty()) json["video_error"] = result.video_error;
  }
  return json;
}

// scenario.yaml, log_columns.json and, last, metrics.json into the staging folder.
void writeRunFiles(const fs::path& staged, const Scenario& scenario, const RunLogs& logs, const nlohmann::json& json) {
  io::writeNewFile(staged / "scenario.yaml", scenarioYaml(scenario));
  // log.csv's columns with their units, for tools that plot it.
  nlohmann::json columns = nlohmann::json::array();
  for (const LogColumn& c : logColumns()) columns.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
  nlohmann::json files = nlohmann::json::array();
  if (logs.csv()) files.push_back("log.csv");
  if (logs.hdf5()) files.push_back("log.h5");
  if (!files.empty()) {  // none with --log none (or mcap alone, which names its own fields)
    io::writeNewFile(staged / "log_columns.json",
                     nlohmann::json{{"file", files.front()}, {"files", files}, {"columns", columns}}
                             .dump(1) +
                         "\n");
  }
  // Last, so that a folder with a metrics.json saying complete has all its files.
  io::writeNewFile(staged / "metrics.json", json.dump(2) + "\n");
}

void runInto(const io::RunFolder& folder, const Scenario& scenario, const RunOptions& options,
             std::chrono::steady_clock::time_point wall_start, RunResult& result) {
  sim::resetMujocoWarnings();
  RunPlant p(scenario, options);
  checkCommandWalkable(scenario, p.controller.locomotionModel());
  const fs::path staged = folder.staging();
  RunLogs logs(staged, options.log_csv, options.log_hdf5, options.log_mcap, p.setup.robot);
  std::optional<RunVideo> video;
  if (options.video) video.emplace(p.sim, staged, result.video_error);
  FaultReport faults(scenario.faults);
  RunFaults fault_watch(faults);
  RunNotices notices(options.notice, scenario.step_frequency);
  if (const std::string beyond = commandBeyondLimitsNotice(scenario, p.controller.locomotionModel());
      !beyond.empty() && options.notice)
    options.notice(beyond);
  RunRecorder recorder(scenario.step_frequency, p.setup.robot.totalMass() + scenario.payload.mass,
                       scenario.stall_after, model::JointSpeedEnvelope(p.setup.robot));
  if (!scenario.path.empty()) recorder.setPath(scenario.path);
  RunProgress progress(recorder.progress(), options.progress);
  std::vector<RunObserver*> observers = {&fault_watch, &logs};
  if (video) observers.push_back(&*video);
  observers.push_back(&notices);
  observers.push_back(&progress);

  const double loop_wall = simulate(scenario, options, p, recorder, observers, result);
  notices.finish(p.sim.time());
  logs.close(folder.target());
  if (video) result.video_frames = video->finish(result.video_error);
  Metrics m = recorder.finish();
  m.fell = result.fell;
  m.sim_time_s = p.sim.time();
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.real_time_factor = loop_wall > 0 ? p.sim.time() / loop_wall : 0.0;
  // Of the closed loop's wall time, the share outside mj_step: controller,
  // actuators, sensors and logging (model building and start-up excluded).
  m.outside_step_share = loop_wall > 0 ? std::max(0.0, 1.0 - p.sim.stepWallSeconds() / loop_wall) : 0.0;
  m.complete = !result.interrupted;
  // On a path the target is the goal as MuJoCo has the body, not as its estimate does.
  if (!scenario.path.empty() && result.target_reached && !m.path.goal_reached) {
    result.target_reached = false;
    result.time_to_target = -1.0;
  }
  result.metrics = m;
  result.mode = p.setup.params.mode;
  writeRunFiles(staged, scenario, logs, runJson(scenario, options, p, faults, result));
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  RunResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  // First, before any work: may the run folder be written at all?
  io::RunFolder folder(options.out_dir);
  result.target = result.out_dir = folder.target().string();
  result.notes = folder.notes();
  try {
    runInto(folder, scenario, options, wall_start, result);
  } catch (...) {
    folder.discard();  // ours, and unfinished: the target is untouched
    throw;
  }
  result.out_dir = folder.publish(result.metrics.complete).string();
  return result;
}

}  // namespace leggo::experiment

