#include "leggo/experiment/scenario_runner.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <memory>

#include "leggo/control/controller.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/experiment/fall_detector.hpp"
#include "leggo/experiment/hdf5_log.hpp"
#include "leggo/experiment/fault_report.hpp"
#include "leggo/sim/mujoco_warnings.hpp"
#include "leggo/experiment/run_log.hpp"
#include "leggo/experiment/run_recorder.hpp"
#include "leggo/sim/simulator.hpp"
#include "leggo/experiment/video_recorder.hpp"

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

// "RL failed at 15.23 s (tibia, torque_tracking)" for each leg newly failed;
// the IMU's loss or return.
std::string healthNotice(const control::LegHealthData& h, int failed_before, bool imu_before) {
  std::string line;
  if (h.failed_legs != failed_before) {
    for (int i = 0; i < model::kNumLegs; ++i) {
      const control::LegHealth& leg = h.legs[static_cast<std::size_t>(i)];
      if (!leg.failed) continue;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s failed at %.2f s (%s, %s)", line.empty() ? "" : "; ",
                    std::string(model::kLegNames[static_cast<std::size_t>(i)]).c_str(), leg.since,
                    std::string(model::kJointNames[static_cast<std::size_t>(leg.joint)]).c_str(),
                    std::string(control::toString(leg.reason)).c_str());
      line += buf;
    }
  }
  if (h.imu_ok != imu_before) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%sIMU %s at %.2f s", line.empty() ? "" : "; ", h.imu_ok ? "back" : "lost", h.imu_since);
    line += buf;
  }
  return "leg health: " + line;
}

void runInto(const io::RunFolder& folder, const Scenario& scenario, const RunOptions& options,
             std::chrono::steady_clock::time_point wall_start, RunResult& result) {
  const ScenarioSetup setup = loadScenarioSetup(scenario);
  sim::resetMujocoWarnings();
  const model::RobotModel& robot = setup.robot;
  control::Controller controller(robot, setup.params, setup.gaits, scenario.gait);
  sim::SimOptions sim_options = setup.sim;
  sim_options.seed = options.seed.value_or(scenario.seed);
  sim::Simulator sim(robot, scenario.terrain, sim_options);
  sim.reset(controller.standingPosture());
  sim.setFaults(scenario.faults);

  const fs::path staged = folder.staging();
  std::unique_ptr<CsvLogWriter> csv;
  if (options.log_csv) {
    csv = std::make_unique<CsvLogWriter>((staged / "log.csv").string());
    if (!csv->ok()) throw io::OutputError("cannot write " + (staged / "log.csv").string() + ": " + csv->error());
  }
  std::unique_ptr<Hdf5LogWriter> h5;
  if (options.log_hdf5) {
    h5 = std::make_unique<Hdf5LogWriter>((staged / "log.h5").string());
    if (!h5->ok()) throw io::OutputError("cannot write log.h5: " + h5->error());
  }
  const auto logsOk = [&] { return (!csv || csv->ok()) && (!h5 || h5->ok()); };

  std::unique_ptr<VideoRecorder> video;
  if (options.video) {
    try {
      video = std::make_unique<VideoRecorder>(sim.model(), (staged / "video.mp4").string());
    } catch (const VideoError& e) {
      result.video_error = e.what();
    }
  }

  RunRecorder recorder(scenario.step_frequency, robot.totalMass() + scenario.payload.mass);
  const FallDetector falls(scenario.fall_height, scenario.fall_tilt);
  locomotion::Limiter last_limiter = locomotion::Limiter::None;
  double last_scale = 1.0;
  double last_target = scenario.step_frequency;
  plant::JointCommand command;
  const double period = controller.period();
  const long max_ticks = std::lround(scenario.duration / period);
  const auto loop_start = std::chrono::steady_clock::now();
  auto last_progress = loop_start;
  const Eigen::Vector2d start_xy = sim.truth().position.head<2>();
  FaultReport faults(scenario.faults);
  int failed_legs = 0;
  bool imu_ok = true;

  for (long k = 0; k < max_ticks; ++k) {
    if (options.stop != nullptr && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    if (!logsOk()) break;  // a full disk: no point simulating what cannot be kept
    const double t = sim.time();
    const trajectory::Twist twist = scenario.commandAt(t);
    const plant::PlantState& sensed = sim.sense();
    controller.tick(sensed, twist, command);
    sim.setBodyForce(scenario.pushAt(t));
    sim.step(command);
    const sim::GroundTruth truth = sim.truth();
    faults.observe(sim.time(), truth);
    const RunRow& row = recorder.record(twist, sensed, command, controller, sim, truth);
    if (csv) csv->write(row);
    if (h5) h5->write(row);
    if (video) video->capture(sim.model(), sim.data());

    // Say when the command starts or stops being limited, and by what (as
    // `leggo gait` does); a scale that drifts by under 1 % is no news.
    const locomotion::CommandLimit& limit = controller.locomotionOutput().limit;
    if (limit.limiter != last_limiter || std::abs(limit.scale - last_scale) > 0.01) {
      if (options.notice && (limit.clamped() || last_limiter != locomotion::Limiter::None)) {
        options.notice(limitNotice(limit, row.t));
      }
      last_limiter = limit.limiter;
      last_scale = limit.scale;
    }
    // And when the leg-health monitor declares a leg failed or the IMU lost.
    const control::LegHealthData& health = controller.health();
    if (health.failed_legs != failed_legs || health.imu_ok != imu_ok) {
      if (options.notice) options.notice(healthNotice(health, failed_legs, imu_ok));
      failed_legs = health.failed_legs;
      imu_ok = health.imu_ok;
    }
    // Likewise when the closed loop raises the step frequency for the command.
    const locomotion::LocomotionData& loco = controller.locomotionData();
    if (std::abs(loco.step_target - last_target) > 0.02) {
      if (options.notice) options.notice(frequencyNotice(loco.frequency, loco.step_target, row.t));
      last_target = loco.step_target;
    }

    const double travelled = (truth.position.head<2>() - start_xy).norm();
    if (auto fall = falls.check(row.t, truth, sim.groundHeight(truth.position.x(), truth.position.y()), travelled)) {
      result.fell = true;
      result.fall_message = *fall;
      break;
    }
    if (scenario.distance > 0.0 && travelled >= scenario.distance) break;

    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(250)) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - loop_start).count();
        options.progress(row.t, truth.position.x(), wall > 0 ? row.t / wall : 0.0);
      }
    }
  }

  const double loop_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  if (csv && !csv->close()) {
    throw io::OutputError("cannot write " + (staged / "log.csv").string() + ": " + csv->error() +
                          "; nothing was published, " + folder.target().string() + " is unchanged");
  }
  if (h5 && !h5->close()) {
    throw io::OutputError("cannot write log.h5: " + h5->error() + "; nothing was published, " +
                          folder.target().string() + " is unchanged");
  }
  if (video) {
    result.video_frames = video->frames();
    if (!video->finish()) {
      result.video_error = "ffmpeg failed to encode the video";
      std::error_code ec;
      fs::remove(staged / "video.mp4", ec);  // a cut video is no result
    }
    video.reset();
  }
  Metrics m = recorder.finish();
  m.fell = result.fell;
  m.sim_time_s = sim.time();
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.real_time_factor = loop_wall > 0 ? sim.time() / loop_wall : 0.0;
  // Of the closed loop's wall time, the share outside mj_step: controller,
  // actuators, sensors and logging (model building and start-up excluded).
  m.outside_step_share = loop_wall > 0 ? std::max(0.0, 1.0 - sim.stepWallSeconds() / loop_wall) : 0.0;
  m.complete = !result.interrupted;
  result.metrics = m;

  nlohmann::json json = toJson(m);
  json["scenario"] = scenario.name;
  json["seed"] = sim_options.seed;
  json["controller_mode"] = control::toString(setup.params.mode);
  json["state_estimator_filter"] = control::toString(setup.params.estimator.filter);
  result.mode = setup.params.mode;
  json["plant"] = plantJson(sim_options.plant, sim);
  if (result.fell) json["fall"] = result.fall_message;
  const nlohmann::json fault_json = faults.finish(controller.health(), result.fell);
  json["faults"] = fault_json["faults"];
  json["false_alarms"] = fault_json["false_alarms"];
  const sim::MujocoWarnings warnings = sim::mujocoWarnings();
  json["mujoco_warnings"] = {{"count", warnings.count}, {"first", warnings.first}};
  if (options.video) {
    json["video"] = result.video_error.empty();
    if (!result.video_error.empty()) json["video_error"] = result.video_error;
  }
  io::writeNewFile(staged / "scenario.yaml", scenarioYaml(scenario));
  // log.csv's columns with their units, for tools that plot it.
  nlohmann::json columns = nlohmann::json::array();
  for (const LogColumn& c : logColumns()) columns.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
  nlohmann::json files = nlohmann::json::array();
  if (csv) files.push_back("log.csv");
  if (h5) files.push_back("log.h5");
  io::writeNewFile(staged / "log_columns.json",
                   nlohmann::json{{"file", options.log_csv ? "log.csv" : "log.h5"}, {"files", files}, {"columns", columns}}
                           .dump(1) +
                       "\n");
  // Last, so that a folder with a metrics.json saying complete has all its files.
  io::writeNewFile(staged / "metrics.json", json.dump(2) + "\n");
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

