#include "leggo/sim/scenario_runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/control/controller.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/sim/run_log.hpp"
#include "leggo/sim/simulator.hpp"
#include "leggo/sim/video_recorder.hpp"

namespace leggo::sim {
namespace {

namespace fs = std::filesystem;

int stanceCode(control::StanceStatus s) { return static_cast<int>(s); }

// "t = 1.002 s: command (vx 1.000 m/s, …) limited by workspace to (vx 0.597, …), scale 0.597"
std::string limitNotice(const locomotion::CommandLimit& limit, double t) {
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << "t = " << t << " s: command (vx " << limit.requested.vx << " m/s, vy " << limit.requested.vy
      << " m/s, wz " << limit.requested.wz << " rad/s) ";
  if (!limit.clamped()) return msg.str() + "no longer limited";
  msg << "limited by " << locomotion::toString(limit.limiter) << " to (vx " << limit.limited.vx << ", vy "
      << limit.limited.vy << ", wz " << limit.limited.wz << "), scale " << limit.scale;
  return msg.str();
}

// What this run's plant was: the profile, and what the seed drew.
nlohmann::json plantJson(const PlantProfile& profile, const Simulator& sim) {
  const PlantDraw& d = sim.plantDraw();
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

void runInto(const io::RunFolder& folder, const Scenario& scenario, const RunOptions& options,
             std::chrono::steady_clock::time_point wall_start, RunResult& result) {
  const ScenarioSetup setup = loadScenarioSetup(scenario);
  const model::RobotModel& robot = setup.robot;
  control::Controller controller(robot, setup.params, setup.gaits, scenario.gait);
  SimOptions sim_options = setup.sim;
  sim_options.seed = options.seed.value_or(scenario.seed);
  Simulator sim(robot, scenario.terrain, sim_options);
  sim.reset(controller.standingPosture());

  const fs::path staged = folder.staging();
  CsvLogWriter log((staged / "log.csv").string());
  if (!log.ok()) throw io::OutputError("cannot write " + (staged / "log.csv").string() + ": " + log.error());

  std::unique_ptr<VideoRecorder> video;
  if (options.video) {
    try {
      video = std::make_unique<VideoRecorder>(sim.model(), (staged / "video.mp4").string());
    } catch (const VideoError& e) {
      result.video_error = e.what();
    }
  }

  MetricsAccumulator metrics(scenario.step_frequency, robot.totalMass() + scenario.payload.mass);
  std::array<double, 18> sea_force{}, sea_deflection{};
  locomotion::Limiter last_limiter = locomotion::Limiter::None;
  double last_scale = 1.0;
  RunRow row;
  plant::JointCommand command;
  const double period = controller.period();
  const long max_ticks = std::lround(scenario.duration / period);
  const auto loop_start = std::chrono::steady_clock::now();
  auto last_progress = loop_start;
  const Eigen::Vector2d start_xy = sim.truth().position.head<2>();
  std::array<double, 18> thermal{};

  for (long k = 0; k < max_ticks; ++k) {
    if (options.stop != nullptr && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    if (!log.ok()) break;  // a full disk: no point simulating what cannot be kept
    const double t = sim.time();
    const trajectory::Twist twist = scenario.commandAt(t);
    const plant::PlantState& sensed = sim.sense();
    controller.tick(sensed, twist, command);
    sim.setBodyForce(scenario.pushAt(t));
    sim.step(command);
    const GroundTruth truth = sim.truth();

    row.t = sim.time();
    row.command = twist;
    row.twist = controller.locomotionOutput().applied;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const auto& leg = controller.locomotionOutput().legs[u];
      row.signal[u] = static_cast<int>(leg.signal);
      row.tip_cmd[u] = leg.tip.position;
      row.tip[u] = truth.tip[u];
      row.contact[u] = truth.contact[u];
      row.normal_force[u] = truth.normal_force[u];
    }
    row.tau_cmd = command.tau;
    row.tau = sim.appliedTorque();
    for (int j = 0; j < plant::kNumJoints; ++j) {
      row.q[j] = sim.data()->qpos[7 + j];
      row.qd[j] = sim.data()->qvel[6 + j];
      const SeaActuator& sea = sim.actuators()[static_cast<std::size_t>(j)];
      thermal[static_cast<std::size_t>(j)] = sea.thermalLoad();
      sea_force[static_cast<std::size_t>(j)] = sea.springForce();
      sea_deflection[static_cast<std::size_t>(j)] = sea.deflection();
    }
    row.body_position = truth.position;
    row.body_orientation = truth.orientation;
    row.body_velocity = truth.linear_velocity;
    row.body_rate = truth.angular_velocity;
    row.imu_orientation = sensed.imu.orientation;
    row.imu_gyro = sensed.imu.angular_velocity;
    row.imu_accel = sensed.imu.linear_acceleration;
    row.stance_status = stanceCode(controller.tipController().stanceForces().status);
    const locomotion::CommandLimit& limit = controller.locomotionOutput().limit;
    row.limiter = static_cast<int>(limit.limiter);
    row.limit_scale = limit.scale;
    // Say when the command starts or stops being limited, and by what (as
    // `leggo gait` does); a scale that drifts by under 1 % is no news.
    if (limit.limiter != last_limiter || std::abs(limit.scale - last_scale) > 0.01) {
      if (options.notice && (limit.clamped() || last_limiter != locomotion::Limiter::None)) {
        options.notice(limitNotice(limit, row.t));
      }
      last_limiter = limit.limiter;
      last_scale = limit.scale;
    }
    log.write(row);
    if (video) video->capture(sim.model(), sim.data());
    metrics.add(row);
    metrics.addThermal(thermal);
    metrics.addActuators(sea_force, sea_deflection);

    // Fallen: body too low above the ground under it, or tipped too far.
    const double clearance = truth.position.z() - sim.groundHeight(truth.position.x(), truth.position.y());
    const Eigen::Vector3d up = truth.orientation * Eigen::Vector3d::UnitZ();
    const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
    if (clearance < scenario.fall_height || tilt > scenario.fall_tilt) {
      std::ostringstream msg;
      msg.precision(3);
      msg << "the robot fell at t = " << row.t << " s, " << (truth.position.head<2>() - start_xy).norm()
          << " m from the start: ";
      if (clearance < scenario.fall_height) {
        msg << "body " << clearance << " m above the ground (limit " << scenario.fall_height << " m)";
      } else {
        msg << "body tilted " << tilt << " rad (limit " << scenario.fall_tilt << " rad)";
      }
      result.fell = true;
      result.fall_message = msg.str();
      break;
    }
    if (scenario.distance > 0.0 && (truth.position.head<2>() - start_xy).norm() >= scenario.distance) break;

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
  if (!log.close()) {
    throw io::OutputError("cannot write " + (staged / "log.csv").string() + ": " + log.error() +
                          "; nothing was published, " + folder.target().string() + " is unchanged");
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
  Metrics m = metrics.finish();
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
  json["plant"] = plantJson(sim_options.plant, sim);
  if (result.fell) json["fall"] = result.fall_message;
  if (options.video) {
    json["video"] = result.video_error.empty();
    if (!result.video_error.empty()) json["video_error"] = result.video_error;
  }
  io::writeNewFile(staged / "scenario.yaml", scenarioYaml(scenario));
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

}  // namespace leggo::sim

