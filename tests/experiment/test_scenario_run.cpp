// Scenario files and runs: validation messages, byte-identical logs for a
// scenario and seed, the interrupted run's folder, and the log's schema.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <cstdlib>
#include <map>
#include <vector>
#include <numbers>
#include <Eigen/Geometry>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/experiment/fall_detector.hpp"
#include "leggo/experiment/scenario_runner.hpp"

namespace leggo::experiment {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("leggo_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The columns of a run's log.csv, by name.
struct LogTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  }
};

LogTable readLog(const fs::path& csv) {
  LogTable t;
  std::ifstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream h(line); std::getline(h, cell, ',');) t.names.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream r(line); std::getline(r, cell, ',');) row.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// A short walk: the shipped flat scenario, cut to a few seconds.
Scenario shortWalk(double seconds) {
  Scenario s = loadScenario(test::sourcePath("scenarios/flat_tripod.yaml"));
  s.duration = seconds;
  s.distance = 0.0;
  return s;
}

TEST(ScenarioRun, SameScenarioAndSeedGiveByteIdenticalLogs) {
  const fs::path dir = scratch("determinism");
  const Scenario s = shortWalk(2.5);
  RunOptions a, b;
  a.out_dir = (dir / "a").string();
  b.out_dir = (dir / "b").string();
  runScenario(s, a);
  runScenario(s, b);
  const std::string la = readAll(dir / "a" / "log.csv"), lb = readAll(dir / "b" / "log.csv");
  EXPECT_GT(la.size(), 1000000u);
  EXPECT_EQ(la, lb);
  // Another seed draws other sensor noise: another log.
  RunOptions c = a;
  c.out_dir = (dir / "c").string();
  c.seed = 7;
  runScenario(s, c);
  EXPECT_NE(readAll(dir / "c" / "log.csv"), la);
  fs::remove_all(dir);
}

TEST(ScenarioRun, RunFolderHasLogMetricsAndScenarioAndReplacesAnOldOneWhole) {
  const fs::path dir = scratch("folder");
  RunOptions o;
  o.out_dir = (dir / "run").string();
  // An older run folder, from before the marker: its files only, one of
  // which (a video) the new run does not write.
  fs::create_directories(o.out_dir);
  std::ofstream(dir / "run" / "metrics.json") << R"({"complete": true})";
  std::ofstream(dir / "run" / "video.mp4") << "from an older run";
  const RunResult r = runScenario(shortWalk(2.0), o);
  EXPECT_FALSE(fs::exists(dir / "run" / "video.mp4"));
  EXPECT_TRUE(fs::exists(dir / "run" / ".leggo-run"));
  EXPECT_FALSE(fs::exists(dir / "run.partial"));
  const auto metrics = nlohmann::json::parse(readAll(dir / "run" / "metrics.json"));
  for (const char* key : {"distance_m", "commanded_speed_mps", "mean_speed_mps", "lateral_velocity_rms_mps",
                          "body_height_p2p_m", "tip_tracking_rms_m", "joint_torque_peak_nm", "joint_torque_rms_nm",
                          "fell", "sim_time_s", "wall_time_s", "real_time_factor", "outside_step_share", "complete"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  EXPECT_TRUE(metrics["complete"].get<bool>());
  EXPECT_FALSE(metrics["fell"].get<bool>());
  EXPECT_NEAR(metrics["sim_time_s"].get<double>(), 2.0, 1e-6);
  for (const char* j : {"coxa", "femur", "tibia"}) EXPECT_TRUE(metrics["joint_torque_peak_nm"].contains(j));
  // The log: the documented header, one row per control tick.
  std::ifstream log(dir / "run" / "log.csv");
  std::string header, line;
  std::getline(log, header);
  EXPECT_EQ(header, logHeader());
  int rows = 0;
  while (std::getline(log, line)) ++rows;
  EXPECT_EQ(rows, 1600);
  EXPECT_TRUE(fs::exists(dir / "run" / "scenario.yaml"));
  EXPECT_FALSE(r.fell);
  fs::remove_all(dir);
}

// The controller's estimates against MuJoCo's ground truth (which the
// controller never sees) on the shipped flat walk, realistic plant: the
// issue's targets for odometry and contact detection.
TEST(ScenarioRun, TheStateEstimateAndContactsHoldAgainstTheSimulatorsTruth) {
  const fs::path dir = scratch("estimation");
  RunOptions o;
  o.out_dir = (dir / "run").string();
  runScenario(shortWalk(12.0), o);
  const auto metrics = nlohmann::json::parse(readAll(dir / "run" / "metrics.json"));
  const auto& e = metrics["state_estimation"];
  EXPECT_GT(e["distance_m"].get<double>(), 4.5);
  EXPECT_LT(e["translation_drift_percent"].get<double>(), 2.0);
  EXPECT_LT(e["yaw_drift_deg_per_m"].get<double>(), 0.5);
  EXPECT_LT(e["velocity_rmse_mps"].get<double>(), 0.05);
  EXPECT_GT(metrics["contact_detection"]["f1"].get<double>(), 0.97);
  EXPECT_EQ(metrics["contact_detection"]["missed_touchdowns"].get<int>(), 0);
  EXPECT_TRUE(metrics["false_alarms"].empty()) << metrics["false_alarms"].dump();  // no fault, no failed leg
  fs::remove_all(dir);
}

// Both filters on one walk: the paper's controller does not use the
// estimate, so the two runs are the same walk (the logs' truth columns
// agree) and only the estimates differ. Each must meet the issue's targets
// against MuJoCo's truth.
TEST(ScenarioRun, BothStateEstimatorsHoldAgainstTheSimulatorsTruthOnOneWalk) {
  const fs::path dir = scratch("estimators");
  Scenario s = shortWalk(12.0);
  s.mode = control::ControllerMode::Paper;
  std::map<std::string, nlohmann::json> metrics;
  std::map<std::string, LogTable> logs;
  for (const auto filter : {control::EstimatorFilter::LinearKf, control::EstimatorFilter::InvariantEkf}) {
    const std::string name = control::toString(filter);
    s.estimator = filter;
    RunOptions o;
    o.out_dir = (dir / name).string();
    runScenario(s, o);
    metrics[name] = nlohmann::json::parse(readAll(dir / name / "metrics.json"));
    logs.emplace(name, readLog(dir / name / "log.csv"));
    EXPECT_EQ(metrics[name]["state_estimator_filter"], name);
    const auto& e = metrics[name]["state_estimation"];
    EXPECT_GT(e["distance_m"].get<double>(), 4.5) << name;
    EXPECT_LT(e["translation_drift_percent"].get<double>(), 2.0) << name;
    EXPECT_LT(e["yaw_drift_deg_per_m"].get<double>(), 0.5) << name;
    EXPECT_LT(e["velocity_rmse_mps"].get<double>(), 0.05) << name;
  }
  const LogTable& a = logs.at("linear_kf");
  const LogTable& b = logs.at("invariant_ekf");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  EXPECT_EQ(a.rows.back()[a.column("body_x")], b.rows.back()[b.column("body_x")]);  // the same walk
  EXPECT_NE(a.rows.back()[a.column("est_x")], b.rows.back()[b.column("est_x")]);    // two estimates of it
  fs::remove_all(dir);
}

// The paper's mine failure, in a short walk: the rear-left tibia's linkage
// breaks. The controller is not told; its leg-health monitor must find the
// leg within half a second (the issue's target) and name no other, and the
// closed loop walk on on five legs: no fall, at least half its speed before,
// within 10 cm per metre of its line (the issue's targets), the broken
// leg's foot off the ground (MuJoCo's contact force) once it is parked.
TEST(ScenarioRun, ABrokenTibiaLinkageIsFoundWithinHalfASecondAndBruceWalksOnFive) {
  const fs::path dir = scratch("broken_tibia");
  Scenario s = shortWalk(14.0);
  s.command = {CommandPoint{0.0, {}}, CommandPoint{1.0, {0.3, 0.0, 0.0}}};
  sim::Fault f;
  f.type = sim::FaultType::BrokenLinkage;
  f.t = 5.0;
  f.leg = 2;    // RL
  f.joint = 2;  // tibia
  s.faults = {f};
  RunOptions o;
  o.out_dir = (dir / "run").string();
  runScenario(s, o);
  const auto metrics = nlohmann::json::parse(readAll(dir / "run" / "metrics.json"));
  ASSERT_EQ(metrics["faults"].size(), 1u);
  const auto& found = metrics["faults"][0];
  ASSERT_TRUE(found["detected"].get<bool>()) << found.dump();
  EXPECT_EQ(found["leg"], "RL");
  EXPECT_GE(found["detection_delay_s"].get<double>(), 0.0);
  EXPECT_LE(found["detection_delay_s"].get<double>(), 0.5) << found.dump();
  EXPECT_TRUE(metrics["false_alarms"].empty()) << metrics["false_alarms"].dump();
  EXPECT_FALSE(metrics["fell"].get<bool>());
  EXPECT_GE(found["speed_retained"].get<double>(), 0.5) << found.dump();
  EXPECT_LE(found["heading_deviation_cm_per_m"].get<double>(), 10.0) << found.dump();
  // The log's RL_fn (MuJoCo's foot force) from a second after the
  // detection on: the parked foot stands on nothing. It may touch, briefly:
  // the broken tibia hangs limp below the parked pose, and in the broken
  // tripod's two-legged phase the body sags towards its corner (about 2 s
  // after the fault, for about a tenth of a second, on flat seeds 1-3 with
  // either heading; the park pose does not yet lift a limp tibia higher
  // with the femur). More than a fifth of a second on the ground is
  // walking on it.
  const LogTable log = readLog(dir / "run" / "log.csv");
  const std::size_t t = log.column("t"), column = log.column("RL_fn");
  ASSERT_LT(column, log.names.size());
  const double parked = f.t + found["detection_delay_s"].get<double>() + 1.0;
  int rows = 0;
  double touching = 0.0, before = 0.0;  // s
  for (const auto& row : log.rows) {
    if (row[t] >= parked) {
      if (row[column] > 0.0) touching += row[t] - before;
      ++rows;
    }
    before = row[t];
  }
  EXPECT_GT(rows, 1000);
  EXPECT_LT(touching, 0.2) << "the parked foot stood on the ground";
  fs::remove_all(dir);
}

// The closed loop against the paper's controller on 10 cm rocks, same seed,
// scored on MuJoCo's ground truth: the paper's drifts and turns (the issue:
// up to 3.2 m sideways in 20 m), the closed loop holds its track.
TEST(ScenarioRun, TheClosedLoopHoldsItsTrackOnRocksWhereThePaperControllerDrifts) {
  const fs::path dir = scratch("closed_loop");
  Scenario rocks = loadScenario(test::sourcePath("scenarios/rough_terrain.yaml"));
  rocks.terrain.rock_height = 0.10;
  rocks.distance = 0.0;
  rocks.duration = 30.0;  // about 8.5 m at 0.3 m/s
  nlohmann::json metrics[2];
  for (int closed = 0; closed < 2; ++closed) {
    Scenario s = rocks;
    s.mode = closed ? control::ControllerMode::ClosedLoop : control::ControllerMode::Paper;
    RunOptions o;
    o.out_dir = (dir / (closed ? "closed" : "paper")).string();
    ASSERT_FALSE(runScenario(s, o).fell);
    metrics[closed] = nlohmann::json::parse(readAll(fs::path(o.out_dir) / "metrics.json"));
    EXPECT_EQ(metrics[closed]["controller_mode"], closed ? "closed_loop" : "paper");
  }
  const auto& paper = metrics[0];
  const auto& closed = metrics[1];
  EXPECT_GT(closed["distance_m"].get<double>(), 7.5);
  EXPECT_LT(closed["cross_track_max_m"].get<double>(), 0.15);
  EXPECT_LT(std::abs(closed["heading_change_deg"].get<double>()), 3.0);
  EXPECT_LT(closed["lateral_velocity_rms_mps"].get<double>(), 0.5 * paper["lateral_velocity_rms_mps"].get<double>());
  // What there was to correct (measured, seed 1: 0.37 m against 0.05 m).
  EXPECT_GT(paper["cross_track_max_m"].get<double>(), 0.2);
  fs::remove_all(dir);
}

// Walk-plane posing against MuJoCo's truth, on the shipped 20° ramp: with
// the shipped controller the body pitches to the ramp and the front and
// rear feet stand at the same height in the body frame (the legs as on
// level ground); with posing off (walk_plane_share 0, the same file
// otherwise) the body stays nearer level and the front feet stand over a
// decimetre above the rear ones. Measured while every foot is on the ramp
// (seed 1: posed 19.9°, 5 mm; level 7.1°, 0.18 m).
TEST(ScenarioRun, OnARampTheBodyPosesToTheWalkPlaneAndTheFeetFollow) {
  const fs::path dir = scratch("walk_plane");
  Scenario ramp = loadScenario(test::sourcePath("scenarios/ramp_20deg.yaml"));
  ramp.distance = 0.0;
  ramp.duration = 19.0;  // 0.29 m/s: the body 2 m up the ramp, which starts at 2.5 m
  std::string level_file = readAll(ramp.controller);
  const std::string key = "walk_plane_share: ";
  const std::size_t at = level_file.find(key);
  ASSERT_NE(at, std::string::npos);
  level_file.replace(at, level_file.find(' ', at + key.size()) - at, key + "0.0");
  // Held level on the ramp a rear tibia, flung through its swing, passes
  // three times its rated speed and the leg-health monitor takes it for a
  // failed encoder (seeds 1 and 3): parked, that leg would stand 15 cm up
  // and the posture measured would be a five-legged one. The reaction is off
  // in the level file; the shipped, posed walk raises no alarm.
  const std::string react = "react: true";
  const std::size_t r = level_file.find(react);
  ASSERT_NE(r, std::string::npos);
  level_file.replace(r, react.size(), "react: false");
  std::ofstream(dir / "controller_level.yaml") << level_file;
  struct Posture { double pitch_deg = 0.0, front_minus_rear = 0.0; int samples = 0; };
  Posture seen[2];
  for (int posed = 0; posed < 2; ++posed) {
    Scenario s = ramp;
    if (!posed) s.controller = (dir / "controller_level.yaml").string();
    RunOptions o;
    o.out_dir = (dir / (posed ? "posed" : "level")).string();
    ASSERT_FALSE(runScenario(s, o).fell);
    if (posed) {
      const auto metrics = nlohmann::json::parse(readAll(fs::path(o.out_dir) / "metrics.json"));
      EXPECT_TRUE(metrics["false_alarms"].empty()) << metrics["false_alarms"].dump();
    }
    const LogTable log = readLog(fs::path(o.out_dir) / "log.csv");
    const std::size_t x = log.column("body_x"), qw = log.column("body_qw"), qx = log.column("body_qx"),
                      qy = log.column("body_qy"), qz = log.column("body_qz");
    const std::size_t fl = log.column("FL_tip_z"), fr = log.column("FR_tip_z"), rl = log.column("RL_tip_z"),
                      rr = log.column("RR_tip_z");
    Posture& p = seen[posed];
    for (const auto& row : log.rows) {
      // Every foot on the ramp (they reach 0.6 m either way), the body posed
      // (walk_plane_time 1.5 s: about 0.45 m of walking).
      if (row[x] < 3.9 || row[x] > 4.5) continue;
      const Eigen::Quaterniond q(row[qw], row[qx], row[qy], row[qz]);
      const Eigen::Vector3d nose = q.normalized() * Eigen::Vector3d::UnitX();
      p.pitch_deg += std::atan2(nose.z(), nose.head<2>().norm()) * 180.0 / std::numbers::pi;
      p.front_minus_rear += 0.5 * (row[fl] + row[fr]) - 0.5 * (row[rl] + row[rr]);
      ++p.samples;
    }
    ASSERT_GT(p.samples, 100) << "the body never got up the ramp";
    p.pitch_deg /= p.samples;
    p.front_minus_rear /= p.samples;
  }
  const Posture& level = seen[0];
  const Posture& posed = seen[1];
  EXPECT_NEAR(posed.pitch_deg, 20.0, 2.0);
  EXPECT_LT(std::abs(posed.front_minus_rear), 0.03);
  EXPECT_LT(level.pitch_deg, 12.0);
  EXPECT_GT(level.front_minus_rear, 0.10);
  fs::remove_all(dir);
}

TEST(ScenarioRun, AnInterruptedRunLeavesAValidFolderMarkedIncomplete) {
  const fs::path dir = scratch("interrupt");
  std::atomic<bool> stop{true};
  RunOptions o;
  o.out_dir = (dir / "run").string();
  o.stop = &stop;
  const RunResult r = runScenario(shortWalk(5.0), o);
  EXPECT_TRUE(r.interrupted);
  const auto metrics = nlohmann::json::parse(readAll(dir / "run" / "metrics.json"));
  EXPECT_FALSE(metrics["complete"].get<bool>());
  EXPECT_EQ(readAll(dir / "run" / "log.csv").substr(0, 2), "t,");
  fs::remove_all(dir);
}

// Interrupted in the middle (the first progress report, a quarter second of
// wall time in): the folder holds the ticks simulated so far, each row
// whole, and says it is incomplete.
TEST(ScenarioRun, AnInterruptMidRunKeepsTheTicksSoFar) {
  const fs::path dir = scratch("interrupt_mid");
  std::atomic<bool> stop{false};
  RunOptions o;
  o.out_dir = (dir / "run").string();
  o.stop = &stop;
  double stopped_at = 0.0;
  o.progress = [&](double t, double, double) {
    if (!stop.load()) stopped_at = t;
    stop.store(true);
  };
  const RunResult r = runScenario(shortWalk(60.0), o);
  ASSERT_TRUE(r.interrupted);
  ASSERT_GT(stopped_at, 0.0);
  const auto metrics = nlohmann::json::parse(readAll(dir / "run" / "metrics.json"));
  EXPECT_FALSE(metrics["complete"].get<bool>());
  const double sim_time = metrics["sim_time_s"].get<double>();
  EXPECT_GE(sim_time, stopped_at);
  EXPECT_LT(sim_time, stopped_at + 0.01);  // stopped at the next tick, not at the end
  std::istringstream log(readAll(dir / "run" / "log.csv"));
  std::string header, line, last;
  std::getline(log, header);
  long rows = 0;
  while (std::getline(log, line)) {
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, std::lround(sim_time * 800.0));
  // The last row whole: as many columns as the header, ending in a number.
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_TRUE(!last.empty() && std::isdigit(static_cast<unsigned char>(last.back())));
  fs::remove_all(dir);
}

TEST(FallDetector, TiltAndClearanceAgainstTheirLimits) {
  const FallDetector falls(0.2, 0.7);
  sim::GroundTruth g;
  g.position = Eigen::Vector3d(3.0, 0.0, 0.45);
  EXPECT_FALSE(falls.check(1.0, g, 0.1, 3.0));  // 0.35 m up, level
  g.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.69, Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(falls.check(1.0, g, 0.1, 3.0));  // just inside the tilt limit
  g.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.71, Eigen::Vector3d(1, 1, 0).normalized()));
  const auto tilted = falls.check(2.5, g, 0.1, 3.0);
  ASSERT_TRUE(tilted);
  EXPECT_NE(tilted->find("t = 2.5 s, 3 m from the start: body tilted 0.71 rad"), std::string::npos) << *tilted;
  g.orientation = Eigen::Quaterniond::Identity();
  const auto low = falls.check(4.0, g, 0.26, 3.0);  // 0.19 m above the ground under it
  ASSERT_TRUE(low);
  EXPECT_NE(low->find("body 0.19 m above the ground (limit 0.2 m)"), std::string::npos) << *low;
}

struct BadScenario {
  const char* file;
  int line;
  const char* key;
};

TEST(ScenarioFiles, InvalidScenariosAreRejectedWithLineAndKey) {
  const std::vector<BadScenario> cases = {
      {"unknown_key.yaml", 6, "colour"},
      {"bad_terrain.yaml", 6, "terrain.type"},
      {"command_order.yaml", 11, "command[1].t"},
      {"negative_duration.yaml", 11, "duration"},
      {"no_command.yaml", 1, "command"},
      {"bad_segment.yaml", 8, "terrain.segments[0].surface"},
      {"escaping_name.yaml", 1, "name"},  // would make the default folder runs/../victim
      {"bad_mode.yaml", 4, "mode"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = std::string(LEGGO_TEST_DATA) + "/bad_scenarios/" + c.file;
    try {
      loadScenario(path);
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
}

// Found by fuzzing (CI): std::filesystem::exists throws on a name longer
// than the OS allows, and a scenario naming such a robot file crashed the
// loader instead of being reported.
TEST(ScenarioFiles, AFileNameTheOsRefusesIsReportedNotThrown) {
  const std::string long_name = std::string(5000, 'J') + ".yaml";
  const std::string text = "name: long\nrobot: " + long_name + "\n"
                           "controller: ../config/controller.yaml\ngaits: ../config/gaits.yaml\n"
                           "terrain: {type: flat}\ngait: tripod\nstep_frequency: 1.0\n"
                           "command: [{t: 0, vx: 0.1}]\nduration: 1\n";
  try {
    loadScenarioFromString(text, test::sourcePath("scenarios/long.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "robot") << e.what();
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("JJJJ"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFiles, AFileThatIsNowhereIsNamedWithWhereItWasLookedFor) {
  // A copied scenario whose ../config paths no longer resolve.
  const std::string text = "name: copied\nrobot: ../config/robots/bruce.yaml\n"
                           "controller: ../nowhere/controller.yaml\ngaits: ../config/gaits.yaml\n"
                           "terrain: {type: flat}\ngait: tripod\nstep_frequency: 1.0\n"
                           "command: [{t: 0, vx: 0.1}]\nduration: 1\n";
  try {
    loadScenarioFromString(text, "/tmp/elsewhere/copied.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), "controller") << what;
    EXPECT_EQ(e.line(), 3) << what;
    EXPECT_NE(what.find("/tmp/nowhere/controller.yaml"), std::string::npos) << what;  // beside the scenario
    EXPECT_NE(what.find("data folder"), std::string::npos) << what;
  }
}

// Faults: each type takes its own keys; the file, line and key of a bad one.
TEST(ScenarioFiles, FaultsAreCheckedByTypeAndSurviveTheDump) {
  const std::string head = "name: f\nrobot: ../config/robots/bruce.yaml\ncontroller: ../config/controller.yaml\n"
                           "gaits: ../config/gaits.yaml\nterrain: {type: flat}\ngait: tripod\nstep_frequency: 1.0\n"
                           "command: [{t: 0, vx: 0.1}]\nduration: 10\nfaults:\n";  // the fault on line 11
  struct Bad {
    std::string fault, key, words;
  };
  const std::vector<Bad> cases = {
      {"  - {t: 1, type: wobbly, leg: RL, joint: tibia}", "faults[0].type", "broken_linkage"},
      {"  - {t: 1, type: limp, leg: XL, joint: tibia}", "faults[0].leg", "FL, ML, RL"},
      {"  - {t: 1, type: limp, leg: RL}", "faults[0].joint", "missing"},
      {"  - {t: 1, type: weak, leg: RL, joint: femur, fraction: 1.5}", "faults[0].fraction", ""},
      {"  - {t: 1, type: weak, leg: RL, joint: femur}", "faults[0].fraction", "missing"},
      {"  - {t: 1, type: imu_dropout, leg: RL}", "faults[0].leg", ""},  // no leg for the IMU
      {"  - {t: 1, type: limp, leg: RL, joint: tibia, bias: 3}", "faults[0].bias", ""},
      {"  - {t: 1, type: torque_bias, leg: RL, joint: tibia, bias: 0}", "faults[0].bias", "no fault"},
      {"  - {t: 12, type: limp, leg: RL, joint: tibia}", "faults[0].t", "duration"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.fault);
    try {
      loadScenarioFromString(head + c.fault + "\n", test::sourcePath("scenarios/f.yaml"));
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), 11) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
    }
  }
  const Scenario good = loadScenarioFromString(
      head + "  - {t: 2, type: weak, leg: MR, joint: femur, fraction: 0.4}\n"
             "  - {t: 3, type: imu_dropout, duration: 0.5}\n"
             "  - {t: 4, type: torque_bias, leg: FL, joint: coxa, bias: -6}\n",
      test::sourcePath("scenarios/f.yaml"));
  const Scenario again = loadScenarioFromString(scenarioYaml(good), test::sourcePath("scenarios/f.yaml"));
  ASSERT_EQ(again.faults.size(), 3u);
  EXPECT_EQ(again.faults[0].type, sim::FaultType::Weak);
  EXPECT_EQ(again.faults[0].leg, 4);
  EXPECT_EQ(again.faults[0].joint, 1);
  EXPECT_DOUBLE_EQ(again.faults[0].fraction, 0.4);
  EXPECT_EQ(again.faults[1].type, sim::FaultType::ImuDropout);
  EXPECT_DOUBLE_EQ(again.faults[1].duration, 0.5);
  EXPECT_FALSE(std::isfinite(again.faults[0].duration));
  EXPECT_DOUBLE_EQ(again.faults[2].bias, -6.0);
}

TEST(ScenarioFiles, ShippedScenariosLoad) {
  for (const char* name : {"flat_tripod", "qualification_course", "tunnel_amble"}) {
    const Scenario s = loadScenario(test::sourcePath(std::string("scenarios/") + name + ".yaml"));
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.command.empty());
  }
  const Scenario course = loadScenario(test::sourcePath("scenarios/qualification_course.yaml"));
  EXPECT_NEAR(course.terrain.length, 25.0, 1e-12);
  EXPECT_EQ(course.terrain.segments.size(), 3u);
}

}  // namespace
}  // namespace leggo::experiment
