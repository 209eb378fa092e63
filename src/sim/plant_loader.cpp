#include "leggo/sim/plant_loader.hpp"

#include <filesystem>
#include <string>

#include "leggo/config/yaml_section.hpp"
#include "leggo/io/data_root.hpp"
#include "leggo/model/math.hpp"

namespace leggo::sim {
namespace {

using config::nonNegative;
using config::Section;

void readTwoMass(Section& a, TwoMassSeaParams& t) {
  // Ranges: what published linear SEAs and ball-screw drives span, widely.
  t.spring_stiffness = a.number("spring_stiffness", {1e4, 1e7}, "N/m", "series spring stiffness");
  t.spring_damping = a.number("spring_damping", nonNegative(1e5), "N·s/m", "series spring damping");
  t.reflected_mass = a.number("reflected_mass", {1.0, 5000.0}, "kg", "motor and nut mass reflected through the screw");
  t.loop_frequency = a.number("force_loop_frequency", {1.0, 200.0}, "Hz", "closed force loop natural frequency");
  t.loop_damping = a.number("force_loop_damping", {0.05, 3.0}, "", "closed force loop damping ratio");
  t.drive_rate = a.number("drive_rate", {800.0, 100000.0}, "Hz", "the drive's force-loop rate");
  t.coulomb_friction = a.number("nut_coulomb_friction", nonNegative(1000.0), "N", "Coulomb friction on the nut");
  t.viscous_friction = a.number("nut_viscous_friction", nonNegative(1e5), "N·s/m", "viscous friction on the nut");
  // The loop form needs ω²m > k: a closed loop slower than the bare
  // spring–mass would need negative gain.
  const double w = 2.0 * model::kPi * t.loop_frequency;
  if (w * w * t.reflected_mass <= t.spring_stiffness) {
    a.fail("force_loop_frequency", "must exceed the spring-mass resonance sqrt(k/m)/2pi (the loop gain Kp = "
                                   "(w^2 m - k)/k would be negative)");
  }
  if (t.drive_rate < 10.0 * t.loop_frequency) {
    a.fail("drive_rate", "must be at least ten times force_loop_frequency to integrate the loop");
  }
}

// One triad of a datasheet IMU; `rate_unit` "rad/s" or "m/s²", `top` the
// widest range that unit may have.
ImuSensorSpec readTriad(Section& t, const std::string& rate_unit, double top) {
  ImuSensorSpec s;
  s.noise_density = t.number("noise_density", nonNegative(top / 100.0), rate_unit + "/√Hz", "white noise density");
  s.bias_instability = t.number("bias_instability", nonNegative(top / 100.0), rate_unit,
                                "the Allan deviation's plateau: a Gauss-Markov wander of the bias");
  if (t.has("bias_correlation_time")) {
    s.bias_correlation_time = t.number("bias_correlation_time", {1.0, 1e5}, "s", "the bias wander's correlation time");
  } else if (s.bias_instability > 0.0) {
    t.fail("bias_instability", "a bias instability needs its bias_correlation_time (s): the wander is a "
                               "Gauss-Markov process, and its time sets where the Allan curve's plateau lies");
  }
  s.turn_on_bias = t.number("turn_on_bias", nonNegative(top / 10.0), rate_unit, "σ of the bias each power-up draws");
  s.scale_error = t.number("scale_error", nonNegative(0.1), "fraction", "σ of each axis's scale-factor error");
  s.range = t.number("range", {top / 1000.0, top}, rate_unit, "full scale: readings saturate here");
  return s;
}

ImuSpec readImu(Section& i) {
  ImuSpec spec;
  spec.rate = i.number("rate", {1.0, 4000.0}, "Hz", "IMU sample rate");
  const std::string kind = i.has("model") ? i.text("model", "datasheet, white_noise or perfect") : "white_noise";
  if (kind == "white_noise") return spec;  // the scenario's noise.imu_* on the truth
  if (kind == "perfect") {
    spec.kind = ImuKind::Perfect;
    return spec;
  }
  if (kind != "datasheet") i.fail("model", "'" + kind + "' is not an IMU model: datasheet, white_noise or perfect");
  spec.kind = ImuKind::Datasheet;
  // A sample is queued until its latency has passed (ImuModel's fixed queue).
  spec.latency = i.number("latency", nonNegative(0.1), "s", "from a sample's time to its delivery");
  spec.misalignment = i.number("misalignment", nonNegative(0.1), "rad", "σ of each triad's rotation off the body axes");
  if (spec.latency * spec.rate > 15.0) i.fail("latency", "holds more than 15 samples in flight at this rate");
  spec.attitude_time_constant = i.number("attitude_time_constant", {0.01, 1000.0}, "s",
                                         "how fast the attitude filter's roll and pitch follow the accelerometer");
  Section g = i.section("gyro", "the gyroscope triad, from the datasheet");
  spec.gyro = readTriad(g, "rad/s", 100.0);  // rad/s: no MEMS gyro reads beyond 5700 °/s
  g.finish();
  Section a = i.section("accel", "the accelerometer triad, from the datasheet");
  spec.accel = readTriad(a, "m/s²", 2000.0);  // m/s²: 200 g
  a.finish();
  return spec;
}

SlamSpec readSlam(Section& s) {
  SlamSpec q;
  q.rate = s.number("rate", {0.1, 1000.0}, "Hz", "poses per second");
  q.latency = s.number("latency", nonNegative(1.0), "s", "from a pose's time to its delivery");
  if (q.latency * q.rate > 15.0) s.fail("latency", "holds more than 15 poses in flight at this rate");
  q.position_noise = s.number("position_noise", nonNegative(1.0), "m", "σ per axis per pose");
  q.yaw_noise = s.number("yaw_noise", nonNegative(1.0), "rad", "σ per pose");
  q.drift = s.number("drift", nonNegative(1.0), "m/√s", "the map's position random walk, per axis");
  q.yaw_drift = s.number("yaw_drift", nonNegative(1.0), "rad/√s", "the map's heading random walk");
  q.dropout_rate = s.number("dropout_rate", nonNegative(10.0), "1/s", "dropouts per second");
  q.dropout_duration = s.number("dropout_duration", nonNegative(60.0), "s", "how long each dropout lasts");
  return q;
}

HeightScanSpec readHeightScan(Section& s) {
  HeightScanSpec h;
  h.rate = s.number("rate", {0.1, 4000.0}, "Hz", "scans per second (at most the control rate)");
  h.latency = s.number("latency", nonNegative(1.0), "s", "from a scan's time to its delivery");
  if (h.latency * h.rate > 3.0) s.fail("latency", "holds more than 3 scans in flight at this rate");
  h.rows = static_cast<int>(s.integer("rows", 1, 64, "rays", "rays along the body's x"));
  h.columns = static_cast<int>(s.integer("columns", 1, 64, "rays", "rays across it"));
  if (h.rows * h.columns > plant::HeightScan::kMaxPoints) {
    s.fail("columns", "rows × columns is more than a scan's " + std::to_string(plant::HeightScan::kMaxPoints) + " points");
  }
  h.near = s.number("near", {-5.0, 5.0}, "m", "ahead of the body's origin where the grid starts");
  h.far = s.number("far", {-5.0, 5.0}, "m", "ahead of it where the grid ends");
  if (h.far <= h.near) s.fail("far", "must be ahead of near");
  h.half_width = s.number("half_width", {0.0, 5.0}, "m", "the grid's reach either side of the body's x axis");
  h.mount = s.vector3("mount", {-2.0, 2.0}, "m", "the lidar's position in the body frame");
  h.range_noise = s.number("range_noise", nonNegative(1.0), "m", "σ of each hit's range");
  h.dropout = s.number("dropout", {0.0, 1.0, false, true}, "", "share of rays returning nothing");
  h.max_range = s.number("max_range", {0.1, 200.0}, "m", "beyond it a ray returns nothing");
  return h;
}

ModelErrorSpec readModelError(Section& m) {
  ModelErrorSpec e;
  e.body_mass = m.number("body_mass", nonNegative(0.5), "fraction", "± body mass");
  e.com = m.number("com", nonNegative(0.2), "m", "± body centre of mass, per horizontal axis");
  e.com_height = m.number("com_height", nonNegative(0.2), "m", "± body centre of mass, vertical");
  e.link_mass = m.number("link_mass", nonNegative(0.5), "fraction", "± each link's mass");
  e.inertia = m.number("inertia", nonNegative(0.5), "fraction", "± each body's inertia");
  e.spring = m.number("spring", nonNegative(0.5), "fraction", "± each SEA spring's stiffness");
  e.joint_friction = m.number("joint_friction", nonNegative(0.9), "fraction", "± each joint's linkage friction");
  // Around the scenario's μ, which stays the mean: a run on μ 0.4 ground
  // runs on μ 0.4 give or take this, not on the profile's own ground.
  e.ground_friction = m.numberOr("ground_friction", 0.0, nonNegative(0.9), "fraction",
                                 "± the scenario's foot-ground friction coefficient (terrain.friction)");
  return e;
}

PlantProfile build(Section root, const std::string& source) {
  PlantProfile p;
  p.source = source;
  p.name = root.text("name", "profile name");
  {
    Section a = root.section("actuator", "series elastic actuator model");
    const std::string model = a.text("model", "first_order or two_mass");
    if (model == "first_order") {
      p.actuator = ActuatorModel::FirstOrder;
    } else if (model == "two_mass") {
      p.actuator = ActuatorModel::TwoMass;
      readTwoMass(a, p.two_mass);
    } else {
      a.fail("model", "unknown actuator model '" + model + "' (first_order, two_mass)");
    }
    a.finish();
  }
  {
    Section l = root.section("latency", "delays of the 800 Hz loop");
    p.sensing_delay = static_cast<int>(l.integer("sensing_ticks", 0, kMaxDelayTicks, "ticks", "sensing delay"));
    p.actuation_delay = static_cast<int>(l.integer("actuation_ticks", 0, kMaxDelayTicks, "ticks", "actuation delay"));
    l.finish();
  }
  {
    Section i = root.section("imu", "the body's inertial measurement unit");
    p.imu = readImu(i);
    i.finish();
  }
  {
    Section e = root.section("encoder", "joint angle and velocity sensing");
    p.encoder_bits = static_cast<int>(e.integer("bits", 0, 24, "bits per turn", "resolution (0: exact)"));
    if (p.encoder_bits > 0 && p.encoder_bits < 8) e.fail("bits", "below 8 bits a joint cannot be controlled (0: exact)");
    p.velocity_filter = e.number("velocity_filter", nonNegative(2000.0), "Hz",
                                 "filter on encoder differences (0: the true velocity)");
    e.finish();
  }
  {
    Section f = root.section("joint_friction", "friction in each joint's linkage");
    p.joint_coulomb = f.number("coulomb", nonNegative(20.0), "N·m", "Coulomb friction");
    p.joint_viscous = f.number("viscous", nonNegative(20.0), "N·m·s/rad", "viscous friction");
    f.finish();
  }
  {
    Section ph = root.section("physics", "the simulation's integration");
    p.physics_rate = ph.number("rate", {400.0, 20000.0}, "Hz", "MuJoCo steps per second");
    p.ground_time_constant = ph.number("ground_time_constant", {1e-4, 0.1}, "s", "firm ground's contact time constant");
    // MuJoCo's soft contact needs a time constant of at least two steps.
    if (p.ground_time_constant < 2.0 / p.physics_rate) {
      ph.fail("ground_time_constant", "must be at least two physics steps (2 / rate) for MuJoCo's contact to be stable");
    }
    p.ground_impratio = ph.numberOr("ground_impratio", 1.0, {1.0, 1000.0}, "",
                                    "MuJoCo's friction-to-normal contact impedance ratio (1: MuJoCo's default)");
    ph.finish();
  }
  {
    Section w = root.section("drive_watchdog", "what the drives do when the controller falls silent");
    p.drive_command_timeout = w.number("command_timeout", {1e-4, 1.0}, "s", "silence that makes the drives damp");
    // Not 0: a watchdog that "damps" with nothing lets the joints fall free.
    p.drive_damping = w.number("damping", {0.1, 100.0}, "N·m·s/rad", "the drives' joint damping then");
    w.finish();
  }
  if (root.has("slam")) {
    Section s = root.section("slam", "the SLAM payload's pose output (lidar + IMU, an EKF pose filter)");
    p.slam = readSlam(s);
    s.finish();
  }
  if (root.has("height_scan")) {
    Section s = root.section("height_scan", "the lidar's scan of the ground around the robot (perception)");
    p.height_scan = readHeightScan(s);
    s.finish();
  }
  if (root.has("model_error")) {
    Section m = root.section("model_error", "how far each seed's plant may differ from the description");
    p.model_error = readModelError(m);
    m.finish();
  }
  root.finish();
  return p;
}

}  // namespace

PlantProfile loadPlantProfile(const std::string& path, const config::Overrides& overrides) {
  return Section::loadOverridden(path, overrides, [&](Section s) { return build(std::move(s), path); });
}

PlantProfile loadPlantProfileFromString(const std::string& text, const std::string& name) {
  return build(Section::parseString(text, name), name);
}

std::string defaultPlantProfilePath() {
  return (io::dataRoot() / "config" / "plants" / "realistic.yaml").string();
}

}  // namespace leggo::sim
