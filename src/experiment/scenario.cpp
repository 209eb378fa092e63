#include "leggo/experiment/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "leggo/config/consistency.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/io/data_root.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/model/math.hpp"

namespace leggo::experiment {
namespace {

using config::nonNegative;
using config::Section;

// s: about one tick of the 800 Hz loop (1.25 ms). A run, a push or a fault
// shorter than this never reaches the controller (1e-320 s was accepted).
constexpr double kShortestInterval = 0.001;

// An absolute path, so that the resolved scenario (scenario.yaml in a run
// folder, or one a suite writes) names the same files from anywhere. Looked
// for beside the scenario, then from the working directory, then in leggo's
// source tree (from its root and from its scenarios/); a file in none of them
// is bad input at the scenario's key, saying where it looked.
std::string resolve(Section& root, std::string_view key, std::string_view description,
                    const std::string& scenario_file) {
  namespace fs = std::filesystem;
  const std::string value = root.text(key, description);
  const fs::path p(value);
  // The non-throwing forms: a name the OS refuses (too long, bad bytes) is
  // simply not found.
  std::error_code ec;
  const auto found = [&ec](const fs::path& candidate) { return fs::exists(candidate, ec) && !ec; };
  const auto absolute = [&ec](const fs::path& candidate) {
    const fs::path a = fs::absolute(candidate, ec);
    return (ec ? candidate : a).lexically_normal().string();
  };
  if (p.is_absolute()) {
    if (found(p)) return value;
    root.fail(key, "no such file '" + value + "'");
  }
  const fs::path beside = fs::path(scenario_file).parent_path() / p;
  if (found(beside)) return absolute(beside);
  if (found(p)) return absolute(p);
  // In leggo's data (the source tree, or share/leggo when installed): as
  // written from its root, or as a shipped scenario would mean it (from
  // scenarios/, so that a copied scenario's ../config/… still finds the
  // shipped files).
  const fs::path in_source = io::dataRoot() / p;
  if (found(in_source)) return in_source.lexically_normal().string();
  const fs::path in_scenarios = io::dataRoot() / "scenarios" / p;
  if (found(in_scenarios)) return in_scenarios.lexically_normal().string();
  const auto shown = [](const fs::path& candidate) {
    const std::string s = candidate.lexically_normal().string();
    return s.size() > 200 ? s.substr(0, 200) + "…" : s;
  };
  root.fail(key, "no such file '" + shown(p) + "': looked beside the scenario (" + shown(beside) +
                     "), from the working directory (" + shown(absolute(p)) + ") and in leggo's data folder (" +
                     shown(in_source) + ", " + shown(in_scenarios) + ")");
}

sim::SurfaceType surfaceNamed(Section& s, const std::string& key, const std::string& name) {
  if (name == "rock") return sim::SurfaceType::Rock;
  if (name == "dirt") return sim::SurfaceType::Dirt;
  if (name == "grass") return sim::SurfaceType::Grass;
  if (name == "flat") return sim::SurfaceType::Flat;
  s.fail(key, "unknown surface '" + name + "' (rock, dirt, grass, flat)");
}

// μ of the foot on the ground: what a scenario may ask for, and what a
// plant's draw around it must stay within.
const config::Range kFrictionRange{0.01, 5.0, false, false};

// The terrain's own keys; a course's segments are read by the caller.
sim::TerrainSpec readTerrain(Section& s) {
  sim::TerrainSpec t;
  t.type = s.text("type", "terrain type");
  if (t.type != "flat" && t.type != "rough" && t.type != "grass" && t.type != "course" && t.type != "tunnel") {
    s.fail("type", "unknown terrain type '" + t.type + "' (flat, rough, grass, course, tunnel)");
  }
  t.friction = s.numberOr("friction", t.friction, kFrictionRange, "",
                          "foot-ground friction coefficient (the realistic plant draws around it; it stays the mean)");
  t.rock_height = s.numberOr("rock_height", t.rock_height, nonNegative(0.5), "m", "tallest rock");
  t.rock_density = s.numberOr("rock_density", t.rock_density, nonNegative(100.0), "1/m²", "rocks per square metre");
  t.dirt_height = s.numberOr("dirt_height", t.dirt_height, nonNegative(0.2), "m", "dirt undulation");
  t.grass_softness = s.numberOr("grass_softness", t.grass_softness, {0.002, 1.0}, "s", "grass contact time constant");
  t.grass_depth = s.numberOr("grass_depth", t.grass_depth, {0.001, 0.3}, "m", "how far feet sink into grass");
  t.length = s.numberOr("length", t.length, {0.1, 500.0}, "m", "terrain length ahead of the start pad");
  t.width = s.numberOr("width", t.width, {1.5, 100.0}, "m", "terrain width (tunnel: between the walls)");
  t.wall_height = s.numberOr("wall_height", t.wall_height, {0.05, 10.0}, "m", "tunnel wall height");
  t.start_pad = s.numberOr("start_pad", t.start_pad, {1.0, 100.0}, "m", "flat ground at the start");
  if (s.has("rock_shape")) {
    const std::string shape = s.text("rock_shape", "round (bumps up to rock_height) or block (square, rock_height tall)");
    if (shape == "block") {
      t.rock_shape = sim::RockShape::Block;
    } else if (shape != "round") {
      s.fail("rock_shape", "unknown rock shape '" + shape + "' (round, block)");
    }
  }
  t.side_slope = model::radians(s.numberOr("side_slope", 0.0, {-20.0, 20.0}, "deg",
                                           "ground tilted about x beyond the start pad, positive rising to +y"));
  if (t.side_slope != 0.0 && t.type != "flat" && t.type != "rough") {
    s.fail("side_slope", "a side slope tilts flat or rough ground only, not terrain type " + t.type);
  }
  return t;
}

sim::TerrainFeature readFeature(Section& f) {
  sim::TerrainFeature out;
  const std::string kind = f.text("type", "ramp, step, stairs or box");
  out.at = f.number("at", {0.0, 1e4}, "m", kind == "box" ? "x of the box's centre" : "x where it starts");
  if (kind == "ramp") {
    out.kind = sim::FeatureKind::Ramp;
    out.length = f.number("length", {0.1, 500.0}, "m", "ramp length along x");
    out.angle = model::radians(f.number("angle", {-35.0, 35.0}, "deg", "slope, positive climbing"));
    if (std::abs(out.angle) < model::radians(0.1)) f.fail("angle", "a ramp of under 0.1 deg is flat ground: leave it out");
  } else if (kind == "step") {
    out.kind = sim::FeatureKind::Step;
    out.height = f.number("height", {-0.5, 0.5}, "m", "change of level, positive up");
  } else if (kind == "stairs") {
    out.kind = sim::FeatureKind::Stairs;
    out.rise = f.number("rise", {-0.3, 0.3}, "m", "rise per stair, positive up");
    out.run = f.number("run", {0.1, 5.0}, "m", "run (tread) per stair");
    out.count = static_cast<int>(f.integer("count", 1, 100, "stairs", "number of stairs"));
  } else if (kind == "box") {
    out.kind = sim::FeatureKind::Box;
    out.y = f.numberOr("y", 0.0, {-50.0, 50.0}, "m", "y of the box's centre");
    out.size = f.vector3("size", {0.01, 10.0}, "m", "box extent x, y, z");
  } else {
    f.fail("type", "unknown feature type '" + kind + "' (ramp, step, stairs, box)");
  }
  f.finish();
  return out;
}

// Features along x, in order, each starting where the last one's change of
// level ended, all on the terrain's length after the start pad.
std::vector<sim::TerrainFeature> readFeatures(Section& t, const sim::TerrainSpec& terrain) {
  if (terrain.type == "grass") {
    t.fail("features", "features (ramps, steps, stairs, boxes) cannot stand on terrain type grass (a soft plane)");
  }
  std::vector<sim::TerrainFeature> out;
  double level_end = terrain.start_pad;
  double level = 0.0;
  auto items = t.list("features", "ramps, steps, stairs and boxes along x");
  for (auto& item : items) {
    Section f = item;
    sim::TerrainFeature feature = readFeature(f);
    if (feature.kind != sim::FeatureKind::Box) {
      if (feature.at < level_end) {
        std::ostringstream msg;
        msg << "starts at x = " << feature.at << " m, before " << level_end
            << " m (the start pad's end or the previous feature's)";
        f.fail("at", msg.str());
      }
      level_end = feature.end();
      level += feature.kind == sim::FeatureKind::Step     ? feature.height
               : feature.kind == sim::FeatureKind::Ramp   ? feature.length * std::tan(feature.angle)
                                                     : feature.rise * feature.count;
      if (std::abs(level) > 3.0) f.fail("type", "takes the ground more than 3 m from the start's level");
    } else if (terrain.side_slope != 0.0) {
      f.fail("type", "a box stands on the level along x, which a side slope tilts: leave out side_slope or the box");
    } else if (feature.at - 0.5 * feature.size.x() < terrain.start_pad) {
      f.fail("at", "a box must stand beyond the start pad");
    }
    if (feature.end() > terrain.start_pad + terrain.length) {
      std::ostringstream msg;
      msg << "ends at x = " << feature.end() << " m, beyond the terrain's " << terrain.start_pad + terrain.length
          << " m (start_pad + length)";
      f.fail("at", msg.str());
    }
    out.push_back(feature);
  }
  // A course's grass is a soft slab at the start's level: keep it there.
  if (terrain.type == "course") {
    const auto profile = sim::groundProfile(out, terrain.profileBegin(), terrain.profileEnd());
    double start = terrain.start_pad;
    for (const auto& seg : terrain.segments) {
      if (seg.surface == sim::SurfaceType::Grass) {
        for (const auto& p : profile) {
          if (p.x1 > start && p.x0 < start + seg.length && (p.z0 != 0.0 || p.z1 != 0.0)) {
            std::ostringstream msg;
            msg << "the grass segment from x = " << start << " m must stay at the start's level: move the ramps, "
                << "steps and stairs off it";
            t.fail("features", msg.str());
          }
        }
      }
      start += seg.length;
    }
  }
  return out;
}

}  // namespace

trajectory::Twist Scenario::commandAt(double t) const {
  trajectory::Twist out;
  for (const auto& p : command) {
    if (p.t <= t) out = p.twist;
  }
  return out;
}

namespace {

// One entry of `faults:`: the type decides which keys it takes; any other
// key is refused (finish()), so a misspelt or misplaced one never passes.
sim::Fault readFault(Section fs, double run_duration) {
  sim::Fault f;
  std::string types;
  for (sim::FaultType t : sim::kFaultTypes) types += (types.empty() ? "" : ", ") + std::string(toString(t));
  const std::string type = fs.text("type", "the fault: " + types);
  const auto named = sim::faultTypeNamed(type);
  if (!named) fs.fail("type", "must be one of " + types + ", not '" + type + "'");
  f.type = *named;
  f.t = fs.number("t", nonNegative(1e5), "s", "when the fault starts");
  if (f.t >= run_duration) fs.fail("t", "is at or after the run's duration (" + std::to_string(run_duration) + " s)");
  if (fs.has("duration")) f.duration = fs.number("duration", {kShortestInterval, 1e5}, "s", "how long it lasts (absent: to the end)");
  if (sim::onJoint(f.type)) {
    const std::string leg = fs.text("leg", "FL, ML, RL, FR, MR or RR");
    for (int i = 0; i < model::kNumLegs; ++i)
      if (model::kLegNames[static_cast<std::size_t>(i)] == leg) f.leg = i;
    if (f.leg < 0) fs.fail("leg", "must be FL, ML, RL, FR, MR or RR, not '" + leg + "'");
    const std::string joint = fs.text("joint", "coxa, femur or tibia");
    for (int k = 0; k < model::kJointsPerLeg; ++k)
      if (model::kJointNames[static_cast<std::size_t>(k)] == joint) f.joint = k;
    if (f.joint < 0) fs.fail("joint", "must be coxa, femur or tibia, not '" + joint + "'");
  }
  switch (f.type) {
    case sim::FaultType::Weak:
      f.fraction = fs.number("fraction", {0.0, 1.0, false, true}, "", "share of the peak force left, [0, 1)");
      break;
    case sim::FaultType::EncoderNoise:
      f.noise = fs.number("noise", {1e-6, 3.2}, "rad", "standard deviation of the noise on the reading");
      break;
    case sim::FaultType::TorqueBias:
      f.bias = fs.number("bias", {-1000.0, 1000.0}, "N·m", "offset of the SEA torque reading");
      if (std::abs(f.bias) < 0.01) fs.fail("bias", "is under 0.01 N·m: no fault");
      break;
    default: break;
  }
  fs.finish();
  return f;
}

// What of a joint a fault acts on: two faults on one part at once make no
// physical sense (a drive both limp and locked, an encoder both frozen and
// noisy) and would leave the result to the order the plant applies them in.
const char* partOf(sim::FaultType t) {
  if (sim::onActuator(t)) return "drive";
  if (t == sim::FaultType::EncoderFrozen || t == sim::FaultType::EncoderNoise) return "encoder";
  if (t == sim::FaultType::TorqueBias) return "torque sensor";
  return "IMU";
}

bool overlap(const sim::Fault& a, const sim::Fault& b) { return a.t < b.t + b.duration && b.t < a.t + a.duration; }

void checkCompatible(const Section& item, const sim::Fault& f, const sim::Faults& earlier) {
  for (std::size_t k = 0; k < earlier.size(); ++k) {
    const sim::Fault& e = earlier[k];
    const bool same_place = (f.type == sim::FaultType::ImuDropout && e.type == sim::FaultType::ImuDropout) ||
                            (sim::onJoint(f.type) && sim::onJoint(e.type) && f.jointIndex() == e.jointIndex());
    if (!same_place || std::string_view(partOf(f.type)) != partOf(e.type) || !overlap(f, e)) continue;
    std::ostringstream msg;
    msg << "acts on the same " << partOf(f.type);
    if (sim::onJoint(f.type)) {
      msg << " (" << model::kLegNames[static_cast<std::size_t>(f.leg)] << " "
          << model::kJointNames[static_cast<std::size_t>(f.joint)] << ")";
    }
    msg << " as faults[" << k << "] (" << toString(e.type) << ") while it lasts: one fault per " << partOf(f.type)
        << " at a time; end the first (its duration) before the next begins";
    item.fail("type", msg.str());
  }
}

}  // namespace

Eigen::Vector3d Scenario::pushAt(double t) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& p : pushes) {
    if (t >= p.t && t < p.t + p.duration) f += p.force;
  }
  return f;
}

namespace {

// `terrain`: its type and parameters, a course's segments, its features.
sim::TerrainSpec readScenarioTerrain(Section& root) {
  Section t = root.section("terrain", "the ground");
  sim::TerrainSpec terrain = readTerrain(t);
  if (terrain.type == "course") {
    for (const auto& seg : t.list("segments", "course segments, in order")) {
      Section one = seg;
      sim::TerrainSegment ts;
      const std::string surface = one.text("surface", "rock, dirt, grass or flat");
      ts.surface = surfaceNamed(one, "surface", surface);
      ts.length = one.number("length", {0.1, 500.0}, "m", "segment length");
      one.finish();
      terrain.segments.push_back(ts);
    }
    double total = 0;
    for (const auto& seg : terrain.segments) total += seg.length;
    terrain.length = total;
  }
  if (t.has("features")) terrain.features = readFeatures(t, terrain);
  // A tunnel walked by path has its walls along the path.
  const bool walls_follow_path = terrain.type == "tunnel" && root.has("path");
  if (t.has("tunnel_width") && !walls_follow_path)
    t.fail("tunnel_width", "only for a tunnel walked by path (its walls follow the path; else they are width apart)");
  if (walls_follow_path) {
    terrain.tunnel_width =
        t.number("tunnel_width", {1.0, 20.0}, "m", "between the walls, which follow the path (width: the ground's band)");
  }
  t.finish();
  return terrain;
}

// A tunnel walked by path: its walls follow the path, from 2 m behind its
// first point to 1 m past its last, and must stand on the ground's band
// (terrain.width about y = 0) and its length.
void wallsAlongPath(Section& root, Scenario& s) {
  sim::TerrainSpec& t = s.terrain;
  if (t.type != "tunnel" || s.path.empty()) return;
  const auto& pts = s.path.points;
  const Eigen::Vector2d first(pts[0].x, pts[0].y), second(pts[1].x, pts[1].y);
  const Eigen::Vector2d last(pts.back().x, pts.back().y), before(pts[pts.size() - 2].x, pts[pts.size() - 2].y);
  std::vector<Eigen::Vector2d> line;
  line.reserve(pts.size() + 2);
  line.push_back(first - 2.0 * (second - first).normalized());
  for (const auto& w : pts) line.push_back(Eigen::Vector2d(w.x, w.y));
  line.push_back(last + (last - before).normalized());
  // A tunnel turns at most 120° at a point: sharper, the walls' mitred
  // corners reach out twice the tunnel's half-width and more (at 180°, without end).
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d in = (line[i] - line[i - 1]).normalized(), out = (line[i + 1] - line[i]).normalized();
    if (in.dot(out) < std::cos(model::radians(120.0))) {
      std::ostringstream msg;
      msg << "the path turns by more than 120° at (" << line[i].x() << ", " << line[i].y()
          << ") m: a tunnel's walls cannot follow it there";
      root.fail("path", msg.str());
    }
  }
  const double reach = 0.5 * t.tunnel_width + 0.3;  // m: half the tunnel, a wall's thickness and the mitre's margin
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d& p = line[i];
    if (std::abs(p.y()) + reach > 0.5 * t.width || p.x() < t.profileBegin() || p.x() > t.profileEnd()) {
      std::ostringstream msg;
      msg << "the tunnel's walls along it reach (" << p.x() << ", " << p.y() << ") m ± " << reach
          << " m, off the terrain's ground (width " << t.width << " m about y = 0, x from " << t.profileBegin()
          << " to start_pad + length + 10)";
      root.fail("path", msg.str());
    }
  }
  t.wall_line = std::move(line);
}

// `command`: the twist profile, points at increasing times.
std::vector<CommandPoint> readCommand(Section& root) {
  std::vector<CommandPoint> command;
  for (const auto& item : root.list("command", "twist command profile: [{t, vx, vy, wz}]")) {
    Section c = item;
    CommandPoint p;
    p.t = c.number("t", nonNegative(1e5), "s", "time the command starts");
    p.twist.vx = c.numberOr("vx", 0.0, {-10.0, 10.0}, "m/s", "forward velocity");
    p.twist.vy = c.numberOr("vy", 0.0, {-10.0, 10.0}, "m/s", "leftward velocity");
    p.twist.wz = c.numberOr("wz", 0.0, {-10.0, 10.0}, "rad/s", "yaw rate");
    if (!command.empty() && p.t < command.back().t + kShortestInterval) {
      c.fail("t", "command times must increase, each at least 1 ms after the one before");
    }
    c.finish();
    command.push_back(p);
  }
  if (command.empty()) root.fail("command", "needs at least one point");
  return command;
}

// `command`, or `path` (and the robot stands still until the path's start).
void readCommandOrPath(Section& root, Scenario& s) {
  if (!root.has("path")) {
    s.command = readCommand(root);
    return;
  }
  if (root.has("command")) root.fail("command", "give a command or a path, not both");
  s.path = readScenarioPath(root);
  s.command = {CommandPoint{}};
}

// `payload`: a mass (known, at the centre of mass), or a mapping of mass, position, known.
Payload readPayload(Section& root) {
  Payload payload;
  if (root.isMapping("payload")) {
    Section pl = root.section("payload", "a mass fixed to the body");
    payload.mass = pl.number("mass", nonNegative(100.0), "kg", "payload mass");
    if (pl.has("position")) {
      payload.position = pl.vector3("position", {-1.0, 1.0}, "m", "payload position in the body frame");
    }
    payload.known = pl.has("known") ? pl.boolean("known", "whether the controller is told its mass") : true;
    pl.finish();
  } else {
    payload.mass = root.numberOr("payload", 0.0, nonNegative(100.0), "kg", "payload on the body (known, at the CoM)");
  }
  return payload;
}

// `pushes`: external forces on the body, each for a while.
std::vector<Push> readPushes(Section& root) {
  std::vector<Push> pushes;
  if (root.has("pushes")) {
    for (const auto& item : root.list("pushes", "external forces on the body: [{t, duration, force}]")) {
      Section ps = item;
      Push p;
      p.t = ps.number("t", nonNegative(1e5), "s", "when the push starts");
      p.duration = ps.number("duration", {kShortestInterval, 100.0}, "s", "how long it lasts");
      p.force = ps.vector3("force", {-5000.0, 5000.0}, "N", "force on the body's centre of mass, world frame");
      ps.finish();
      pushes.push_back(p);
    }
  }
  return pushes;
}

// `noise`: the sensors' noise standard deviations and biases.
sim::NoiseSpec readNoise(Section& root) {
  sim::NoiseSpec noise;
  Section n = root.section("noise", "sensor noise standard deviations");
  noise.joint_position = n.numberOr("joint_position", 0.0, nonNegative(1.0), "rad", "encoder noise");
  noise.joint_velocity = n.numberOr("joint_velocity", 0.0, nonNegative(10.0), "rad/s", "joint velocity noise");
  noise.joint_torque = n.numberOr("joint_torque", 0.0, nonNegative(100.0), "N·m", "SEA torque noise");
  noise.imu_orientation = n.numberOr("imu_orientation", 0.0, nonNegative(1.0), "rad", "IMU attitude noise");
  noise.imu_gyro = n.numberOr("imu_gyro", 0.0, nonNegative(10.0), "rad/s", "gyro noise");
  noise.imu_accel = n.numberOr("imu_accel", 0.0, nonNegative(100.0), "m/s²", "accelerometer noise");
  noise.imu_gyro_bias = n.numberOr("imu_gyro_bias", 0.0, nonNegative(1.0), "rad/s", "gyro bias (drawn once)");
  noise.imu_accel_bias = n.numberOr("imu_accel_bias", 0.0, nonNegative(10.0), "m/s²", "accelerometer bias");
  n.finish();
  return noise;
}

Scenario buildScenario(Section root, const std::string& path) {
  Scenario s;
  s.source = path;
  s.name = root.text("name", "scenario name (also the default run folder)");
  if (!io::isPlainName(s.name)) {
    root.fail("name", "'" + s.name + "' is not a plain folder name (letters, digits and ._+-, not starting with "
                      "a dot, at most 128 characters): it names the default run folder runs/<name>");
  }
  s.description = root.has("description") ? root.text("description", "what the experiment is") : "";
  s.robot = resolve(root, "robot", "robot description file", path);
  s.controller = resolve(root, "controller", "controller parameter file", path);
  if (root.has("mode")) s.mode = config::readControllerMode(root, "paper or closed_loop, overriding the controller file's");
  if (root.has("estimator"))
    s.estimator = config::readEstimatorFilter(root, "estimator",
                                              "linear_kf or invariant_ekf, overriding the controller file's");
  s.gaits = resolve(root, "gaits", "gait table file", path);
  s.plant = root.has("plant") ? resolve(root, "plant", "plant profile file", path) : sim::defaultPlantProfilePath();
  if (root.has("controller_overrides"))
    s.controller_overrides = root.overrides("controller_overrides", "controller keys set over the controller file's");
  if (root.has("plant_overrides"))
    s.plant_overrides = root.overrides("plant_overrides", "plant profile keys set over the profile's");
  s.terrain = readScenarioTerrain(root);
  s.gait = root.text("gait", "gait name from the gait table");
  s.step_frequency = root.number("step_frequency", {0.05, 10.0}, "Hz", "step frequency");
  readCommandOrPath(root, s);
  wallsAlongPath(root, s);
  s.duration = root.number("duration", {kShortestInterval, 1e5}, "s", "longest simulated time");
  s.distance = root.numberOr("distance", 0.0, nonNegative(1e4), "m",
                             "stop when this far along the commanded path (0: never)");
  if (!s.path.empty() && s.distance > 0.0) root.fail("distance", "a run on a path ends at its goal: give no distance");
  s.stall_after = root.numberOr("stall_after", s.stall_after, {0.1, 1e5}, "s",
                                "end the run as stalled when it has made no progress along the commanded path for "
                                "this long while asked to move");
  if (root.has("seed"))
    s.seed = static_cast<std::uint64_t>(
        root.integer("seed", 0, kMaxSeed, "", "random seed: the sensor noise, and the plant and terrain unless named"));
  if (root.has("plant_seed"))
    s.plant_seed = static_cast<std::uint64_t>(
        root.integer("plant_seed", 0, kMaxSeed, "", "the plant's model error draw (default: seed)"));
  if (root.has("terrain_seed"))
    s.terrain_seed = static_cast<std::uint64_t>(
        root.integer("terrain_seed", 0, kMaxSeed, "", "the terrain's rocks and undulation (default: seed)"));
  s.payload = readPayload(root);
  s.pushes = readPushes(root);
  if (root.has("faults")) {
    for (const auto& item : root.list("faults", "injected faults: [{t, type, leg, joint, ...}] (README)")) {
      sim::Fault f = readFault(item, s.duration);
      checkCompatible(item, f, s.faults);
      s.faults.push_back(f);
    }
  }
  if (root.has("noise")) s.noise = readNoise(root);
  if (root.has("fall")) {
    Section f = root.section("fall", "when the robot counts as fallen");
    s.fall_height = f.numberOr("height", s.fall_height, {0.01, 2.0}, "m", "body height above ground");
    s.fall_tilt = f.numberOr("tilt", s.fall_tilt, {0.05, 3.2}, "rad", "roll or pitch");
    f.finish();
  }
  root.finish();
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& path) { return buildScenario(Section::parseFile(path), path); }

Scenario loadScenarioFromString(const std::string& text, const std::string& name) {
  return buildScenario(Section::parseString(text, name), name);
}

ScenarioSetup loadScenarioSetup(const Scenario& scenario) {
  ScenarioSetup setup;
  static_cast<config::RobotSetup&>(setup) = config::loadRobotSetup(
      {scenario.robot, scenario.controller, scenario.gaits, scenario.gait, scenario.step_frequency, scenario.mode,
       scenario.estimator, scenario.source, scenario.controller_overrides});
  setup.sim.plant = sim::loadPlantProfile(scenario.plant, scenario.plant_overrides);
  // The simulator runs a whole number of physics steps per control tick.
  const double steps = setup.sim.plant.physics_rate / setup.params.control_rate;
  if (std::abs(steps - std::round(steps)) > 1e-9 || std::round(steps) < 1.0) {
    std::ostringstream msg;
    msg << setup.params.control_rate << " Hz does not divide the plant's " << setup.sim.plant.physics_rate
        << " Hz physics rate (" << scenario.plant << ") into whole steps";
    throw config::ConfigError(scenario.controller, config::lineOfKey(scenario.controller, "control_rate"),
                              "control_rate", msg.str());
  }
  // Pose corrections need a SLAM to come from.
  if (setup.params.localization.enabled && setup.sim.plant.slam.rate <= 0.0) {
    throw config::ConfigError(scenario.plant, config::lineOfKey(scenario.plant, "slam.rate"), "slam.rate",
                              "the controller's localization is enabled (" + scenario.controller +
                                  ") but this plant has no SLAM payload to correct it");
  }
  // A scan is taken at most once a tick.
  if (setup.sim.plant.height_scan.rate > setup.params.control_rate) {
    std::ostringstream msg;
    msg << setup.sim.plant.height_scan.rate << " Hz is above the control rate (" << setup.params.control_rate
        << " Hz, " << scenario.controller << "): a scan is taken at most once a control tick";
    throw config::ConfigError(scenario.plant, config::lineOfKey(scenario.plant, "height_scan.rate"), "height_scan.rate",
                              msg.str());
  }
  // One IMU model per run: a plant whose IMU is its datasheet's (or
  // perfect) leaves the scenario's white IMU noise nothing to add to.
  const auto& n = scenario.noise;
  if (setup.sim.plant.imu.kind != sim::ImuKind::WhiteNoise &&
      (n.imu_orientation > 0.0 || n.imu_gyro > 0.0 || n.imu_accel > 0.0 || n.imu_gyro_bias > 0.0 || n.imu_accel_bias > 0.0)) {
    throw config::ConfigError(scenario.source, config::lineOfKey(scenario.source, "noise"), "noise.imu_*",
                              "the plant " + scenario.plant + " models its IMU itself (imu.model: " +
                                  (setup.sim.plant.imu.kind == sim::ImuKind::Datasheet ? "datasheet" : "perfect") +
                                  "), so the scenario's IMU noise would be added to nothing: remove noise.imu_* "
                                  "(they apply to a plant whose imu.model is white_noise)");
  }
  // The plant draws μ around the scenario's: every draw must be a μ the
  // scenario itself could ask for.
  const double spread = setup.sim.plant.model_error.ground_friction;
  const double lowest = scenario.terrain.friction * (1.0 - spread), highest = scenario.terrain.friction * (1.0 + spread);
  if (!kFrictionRange.contains(lowest) || !kFrictionRange.contains(highest)) {
    std::ostringstream msg;
    msg << "μ " << scenario.terrain.friction << " cannot be honoured by the plant " << scenario.plant
        << ": its model_error.ground_friction ±" << spread * 100.0 << " % would draw μ from " << lowest << " to "
        << highest << ", outside " << kFrictionRange.describe() << "; ask for a μ within "
        << kFrictionRange.min / (1.0 - spread) << " .. " << kFrictionRange.max / (1.0 + spread) << " on this plant";
    throw config::ConfigError(scenario.source, config::lineOfKey(scenario.source, "terrain"), "terrain.friction",
                              msg.str());
  }
  // The robot's own limit on what it may carry (Bruce: 5 kg).
  if (scenario.payload.mass > setup.robot.mass.payload_max) {
    std::ostringstream msg;
    msg << scenario.payload.mass << " kg is more than the robot carries: its payload_max is "
        << setup.robot.mass.payload_max << " kg (" << scenario.robot << ")";
    throw config::ConfigError(scenario.source, config::lineOfKey(scenario.source, "payload"), "payload", msg.str());
  }
  if (scenario.payload.known) setup.params.tip.payload += scenario.payload.mass;
  setup.sim.model.payload = scenario.payload.mass;
  setup.sim.model.payload_position = scenario.payload.position;
  setup.sim.control_rate = setup.params.control_rate;
  setup.sim.noise = scenario.noise;
  setSeeds(setup.sim, scenario);
  return setup;
}

void setSeeds(sim::SimOptions& o, const Scenario& scenario, std::optional<std::uint64_t> seed,
              std::optional<std::uint64_t> plant_seed, std::optional<std::uint64_t> terrain_seed) {
  o.seed = seed.value_or(scenario.seed);
  o.plant_seed = plant_seed.value_or(scenario.plant_seed.value_or(o.seed));
  o.terrain_seed = terrain_seed.value_or(scenario.terrain_seed.value_or(o.seed));
}

namespace {

// The terrain's features, one flow mapping each.
void emitFeatures(YAML::Emitter& y, const std::vector<sim::TerrainFeature>& features) {
  y << YAML::Key << "features" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : features) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "type";
    switch (f.kind) {
      case sim::FeatureKind::Ramp:
        y << YAML::Value << "ramp" << YAML::Key << "at" << YAML::Value << f.at << YAML::Key << "length"
          << YAML::Value << f.length << YAML::Key << "angle" << YAML::Value << model::degrees(f.angle);
        break;
      case sim::FeatureKind::Step:
        y << YAML::Value << "step" << YAML::Key << "at" << YAML::Value << f.at << YAML::Key << "height"
          << YAML::Value << f.height;
        break;
      case sim::FeatureKind::Stairs:
        y << YAML::Value << "stairs" << YAML::Key << "at" << YAML::Value << f.at << YAML::Key << "rise"
          << YAML::Value << f.rise << YAML::Key << "run" << YAML::Value << f.run << YAML::Key << "count"
          << YAML::Value << f.count;
        break;
      case sim::FeatureKind::Box:
        y << YAML::Value << "box" << YAML::Key << "at" << YAML::Value << f.at << YAML::Key << "y" << YAML::Value
          << f.y << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << f.size.x() << f.size.y()
          << f.size.z() << YAML::EndSeq;
        break;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

// `terrain`, every parameter written (the resolved values, defaults included).
void emitTerrain(YAML::Emitter& y, const sim::TerrainSpec& t) {
  y << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "type" << YAML::Value << t.type << YAML::Key << "friction" << YAML::Value << t.friction
    << YAML::Key << "rock_height" << YAML::Value << t.rock_height << YAML::Key << "rock_density" << YAML::Value
    << t.rock_density << YAML::Key << "dirt_height" << YAML::Value << t.dirt_height << YAML::Key << "grass_softness"
    << YAML::Value << t.grass_softness << YAML::Key << "grass_depth" << YAML::Value << t.grass_depth << YAML::Key
    << "length" << YAML::Value << t.length << YAML::Key << "width" << YAML::Value << t.width << YAML::Key
    << "wall_height" << YAML::Value << t.wall_height << YAML::Key << "start_pad" << YAML::Value << t.start_pad
    << YAML::Key << "rock_shape" << YAML::Value << toString(t.rock_shape) << YAML::Key << "side_slope" << YAML::Value
    << model::degrees(t.side_slope);
  if (t.tunnel_width > 0.0) y << YAML::Key << "tunnel_width" << YAML::Value << t.tunnel_width;
  if (!t.segments.empty()) {
    y << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
    for (const auto& seg : t.segments)
      y << YAML::Flow << YAML::BeginMap << YAML::Key << "surface" << YAML::Value << toString(seg.surface) << YAML::Key
        << "length" << YAML::Value << seg.length << YAML::EndMap;
    y << YAML::EndSeq;
  }
  if (!t.features.empty()) emitFeatures(y, t.features);
  y << YAML::EndMap;
}

// The faults, one flow mapping each, with the keys their type has.
void emitFaults(YAML::Emitter& y, const sim::Faults& faults) {
  y << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : faults) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "t" << YAML::Value << f.t << YAML::Key << "type"
      << YAML::Value << std::string(toString(f.type));
    if (std::isfinite(f.duration)) y << YAML::Key << "duration" << YAML::Value << f.duration;
    if (sim::onJoint(f.type)) {
      y << YAML::Key << "leg" << YAML::Value << std::string(model::kLegNames[static_cast<std::size_t>(f.leg)])
        << YAML::Key << "joint" << YAML::Value << std::string(model::kJointNames[static_cast<std::size_t>(f.joint)]);
    }
    if (f.type == sim::FaultType::Weak) y << YAML::Key << "fraction" << YAML::Value << f.fraction;
    if (f.type == sim::FaultType::EncoderNoise) y << YAML::Key << "noise" << YAML::Value << f.noise;
    if (f.type == sim::FaultType::TorqueBias) y << YAML::Key << "bias" << YAML::Value << f.bias;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

void emitOverrides(YAML::Emitter& y, const char* key, const config::Overrides& overrides) {
  if (overrides.empty()) return;
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (const auto& o : overrides) {
    y << YAML::Key << o.key << YAML::Value;
    config::emitValue(y, YAML::Load(o.value));
  }
  y << YAML::EndMap;
}

}  // namespace

std::string scenarioYaml(const Scenario& s) {
  YAML::Emitter y;
  y.SetDoublePrecision(15);
  y << YAML::Comment("resolved by leggo from " + s.source);
  y << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << s.name;
  if (!s.description.empty()) y << YAML::Key << "description" << YAML::Value << s.description;
  y << YAML::Key << "robot" << YAML::Value << s.robot;
  y << YAML::Key << "controller" << YAML::Value << s.controller;
  if (s.mode) y << YAML::Key << "mode" << YAML::Value << control::toString(*s.mode);
  if (s.estimator) y << YAML::Key << "estimator" << YAML::Value << control::toString(*s.estimator);
  y << YAML::Key << "gaits" << YAML::Value << s.gaits;
  y << YAML::Key << "plant" << YAML::Value << s.plant;
  emitOverrides(y, "controller_overrides", s.controller_overrides);
  emitOverrides(y, "plant_overrides", s.plant_overrides);
  emitTerrain(y, s.terrain);
  y << YAML::Key << "gait" << YAML::Value << s.gait << YAML::Key << "step_frequency" << YAML::Value << s.step_frequency;
  if (s.path.empty()) {
    y << YAML::Key << "command" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : s.command)
      y << YAML::Flow << YAML::BeginMap << YAML::Key << "t" << YAML::Value << p.t << YAML::Key << "vx" << YAML::Value
        << p.twist.vx << YAML::Key << "vy" << YAML::Value << p.twist.vy << YAML::Key << "wz" << YAML::Value
        << p.twist.wz << YAML::EndMap;
    y << YAML::EndSeq;
  } else {
    emitScenarioPath(y, s.path);
  }
  y << YAML::Key << "duration" << YAML::Value << s.duration << YAML::Key << "distance" << YAML::Value << s.distance;
  y << YAML::Key << "stall_after" << YAML::Value << s.stall_after;
  y << YAML::Key << "seed" << YAML::Value << s.seed;
  if (s.plant_seed) y << YAML::Key << "plant_seed" << YAML::Value << *s.plant_seed;
  if (s.terrain_seed) y << YAML::Key << "terrain_seed" << YAML::Value << *s.terrain_seed;
  y << YAML::Key << "payload" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mass" << YAML::Value
    << s.payload.mass << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.payload.position.x()
    << s.payload.position.y() << s.payload.position.z() << YAML::EndSeq << YAML::Key << "known" << YAML::Value
    << s.payload.known << YAML::EndMap;
  if (!s.pushes.empty()) {
    y << YAML::Key << "pushes" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : s.pushes)
      y << YAML::Flow << YAML::BeginMap << YAML::Key << "t" << YAML::Value << p.t << YAML::Key << "duration"
        << YAML::Value << p.duration << YAML::Key << "force" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << p.force.x() << p.force.y() << p.force.z() << YAML::EndSeq << YAML::EndMap;
    y << YAML::EndSeq;
  }
  if (!s.faults.empty()) emitFaults(y, s.faults);
  const auto& n = s.noise;
  y << YAML::Key << "noise" << YAML::Value << YAML::BeginMap << YAML::Key << "joint_position" << YAML::Value
    << n.joint_position << YAML::Key << "joint_velocity" << YAML::Value << n.joint_velocity << YAML::Key
    << "joint_torque" << YAML::Value << n.joint_torque << YAML::Key << "imu_orientation" << YAML::Value
    << n.imu_orientation << YAML::Key << "imu_gyro" << YAML::Value << n.imu_gyro << YAML::Key << "imu_accel"
    << YAML::Value << n.imu_accel << YAML::Key << "imu_gyro_bias" << YAML::Value << n.imu_gyro_bias << YAML::Key
    << "imu_accel_bias" << YAML::Value << n.imu_accel_bias << YAML::EndMap;
  y << YAML::Key << "fall" << YAML::Value << YAML::BeginMap << YAML::Key << "height" << YAML::Value << s.fall_height
    << YAML::Key << "tilt" << YAML::Value << s.fall_tilt << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace leggo::experiment
