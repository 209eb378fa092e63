#include "leggo/config/robot_loader.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "leggo/config/yaml_section.hpp"
#include "leggo/model/capability.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/model/math.hpp"

namespace leggo::config {
namespace {

using model::kJointsPerLeg;
using model::kNumLegs;

using model::kPi;
// Physical ranges: from a tabletop hexapod (a few hundred grams, 1 cm links)
// to a large field robot (a tonne, 2 m links). A number outside them is a
// typo or a unit slip, and would give a model MuJoCo or the controller
// cannot make sense of (a 1e-12 kg link, a 1e-9 m thick body).
const Range kLength = {0.01, 5.0};           // m, the paper's reference figures only
const Range kLinkLength = {0.01, 2.0};       // m
const Range kBodySize = {0.02, 3.0};         // m, each side of the body box
const Range kRobotMass = {0.2, 1000.0};      // kg
const Range kLinkMass = {0.005, 100.0};      // kg
const Range kAngle = {-kPi, kPi};            // rad
const Range kTorque = {0.01, 10000.0};       // N·m
const Range kJointSpeed = {0.01, 100.0};     // rad/s
const Range kForce = {1.0, 1e5};             // N, actuator
constexpr double kMinWorkspace = 0.01;       // m, the shortest tip workspace a leg can walk with
constexpr double kMinBodyMass = 0.1;         // kg, a body that carries six legs and a battery

struct RowSpec {
  double mount_yaw = 0.0;
  double foothold_reach = 0.0;
  double foothold_splay = 0.0;
};

model::JointSpec readJoint(Section s) {
  model::JointSpec j;
  j.min = s.number("min", kAngle, "rad", "lower position limit");
  j.max = s.number("max", kAngle, "rad", "upper position limit");
  if (!(j.max > j.min)) {
    std::ostringstream msg;
    msg << "upper limit " << j.max << " rad must be above the lower limit " << j.min << " rad";
    s.fail("max", msg.str());
  }
  j.peak_torque = s.number("peak_torque", kTorque, "N·m", "peak joint torque");
  j.continuous_torque = s.number("continuous_torque", kTorque, "N·m", "continuous joint torque");
  if (j.continuous_torque > j.peak_torque) {
    s.fail("continuous_torque", "continuous torque must not exceed peak_torque");
  }
  j.paper_max_speed = s.number("paper_max_speed", kJointSpeed, "rad/s",
                               "the paper's Table III joint speed, compared only: the envelope is the actuator's");
  s.finish();
  return j;
}

RowSpec readRow(Section s) {
  RowSpec r;
  r.mount_yaw = s.number("mount_yaw", {-kPi / 2, kPi / 2}, "rad",
                         "coxa zero turned from straight sideways towards this row's end");
  r.foothold_reach = s.number("foothold_reach", kLength, "m",
                              "nominal foothold's lateral distance from the coxa pivot");
  r.foothold_splay = s.number("foothold_splay", {-2.0, 2.0}, "m",
                              "nominal foothold's fore-aft offset from the pivot, outwards");
  s.finish();
  return r;
}

// Uniform rod of radius r along x: the shape we assume for every leg link.
model::LinkInertia rodInertia(double mass, double length, double radius) {
  model::LinkInertia li;
  li.mass = mass;
  li.com = Eigen::Vector3d(0.5 * length, 0.0, 0.0);
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  li.inertia = Eigen::Vector3d(0.5 * mass * radius * radius, transverse, transverse);
  return li;
}

model::MassSpec readMass(Section s) {
  model::MassSpec m;
  m.with_battery = s.number("with_battery", kRobotMass, "kg", "total mass with battery");
  m.without_battery = s.number("without_battery", kRobotMass, "kg", "total mass without battery");
  if (m.without_battery > m.with_battery) s.fail("without_battery", "must not exceed with_battery");
  m.payload = s.number("payload", nonNegative(1000.0), "kg", "nominal payload");
  m.payload_max = s.number("payload_max", nonNegative(1000.0), "kg", "largest payload");
  if (m.payload > m.payload_max) s.fail("payload", "must not exceed payload_max");
  s.finish();
  return m;
}

model::PaperFigures readReference(Section s) {
  model::PaperFigures p;
  p.body_length = s.number("body_length", kLength, "m", "L_B, length in stance");
  p.stance_width = s.number("stance_width", kLength, "m", "W_B, width in stance");
  p.body_height = s.number("body_height", kLength, "m", "H_B, body height");
  p.stance_overall_height = s.number("stance_overall_height", kLength, "m", "H_S, overall height in stance");
  p.workspace_length = s.number("workspace_length", kLength, "m", "designed tip workspace length");
  p.kinematic_top_speed = s.number("kinematic_top_speed", {0.01, 20.0}, "m/s", "tripod kinematic top speed");
  p.design_speed = s.number("design_speed", {0.01, 20.0}, "m/s", "design walking speed");
  s.finish();
  return p;
}

model::ActuatorSpec readActuator(Section s) {
  model::ActuatorSpec a;
  a.peak_force = s.number("peak_force", kForce, "N", "peak force");
  a.continuous_force = s.number("continuous_force", kForce, "N", "continuous force");
  if (a.continuous_force > a.peak_force) s.fail("continuous_force", "must not exceed peak_force");
  a.max_linear_speed = s.number("max_linear_speed", {1e-3, 10.0}, "m/s", "maximum linear speed");
  a.force_bandwidth = s.number("force_bandwidth", {0.1, 1000.0}, "Hz", "closed force-loop bandwidth");
  a.mount_distance = s.number("mount_distance", {0.005, 2.0}, "m", "joint axis to the actuator's fixed end");
  a.thermal_time_constant = s.number("thermal_time_constant", {1.0, 1e5}, "s", "winding thermal time constant");
  a.armature = s.number("armature", nonNegative(1.0), "kg·m²", "reflected inertia at each joint");
  a.force_constant = s.number("force_constant", {0.1, 1e5}, "N/A", "actuator force per unit of motor current");
  a.winding_resistance = s.number("winding_resistance", nonNegative(100.0), "Ω", "motor winding resistance (copper loss)");
  s.finish();
  return a;
}

// The body's box and centre of mass (its mass and inertia follow from the
// legs: completeBody()).
model::BodySpec readBody(Section s) {
  model::BodySpec b;
  b.box_size = s.vector3("box_size", kBodySize, "m", "body box size");
  b.box_centre = s.vector3("box_centre", {-3.0, 3.0}, "m", "body box centre in the body frame");
  b.com = s.vector3("com", {-3.0, 3.0}, "m", "body centre of mass in the body frame");
  if (((b.com - b.box_centre).cwiseAbs() - 0.5 * b.box_size).maxCoeff() > 0.0) {
    s.fail("com", "the centre of mass lies outside the body box");
  }
  s.finish();
  return b;
}

void readStance(Section s, model::RobotModel& robot) {
  robot.stance_height = s.number("height", {0.02, 4.0}, "m", "body frame origin above flat ground");
  robot.neighbour_buffer =
      s.number("neighbour_buffer", nonNegative(0.5), "m", "clearance kept between neighbouring tip workspaces");
  s.finish();
}

// What the `legs` section says, before it is mirrored into six legs.
struct LegsSpec {
  double spacing = 0.0, half_width = 0.0, pivot_z = 0.0;
  model::LinkLengths links;
  std::array<model::JointSpec, kJointsPerLeg> joints;
  std::array<double, kJointsPerLeg> link_mass{};
  double link_radius = 0.0;
  std::array<RowSpec, 3> rows;
};

LegsSpec readLegs(Section& legs, model::RobotModel& robot) {
  LegsSpec l;
  l.spacing = legs.number("pivot_spacing", {0.02, 2.0}, "m", "fore-aft distance between neighbouring coxa pivots");
  l.half_width =
      legs.number("pivot_half_width", {0.01, 2.0}, "m", "lateral distance of the coxa pivots from the centre line");
  l.pivot_z = legs.number("pivot_height", {-2.0, 2.0}, "m", "coxa pivot z in the body frame");
  robot.foot_radius = legs.number("foot_radius", {0.002, 0.2}, "m", "radius of the spherical foot");
  {
    Section s = legs.section("links", "link lengths (paper Table I)");
    l.links.coxa = s.number("coxa", kLinkLength, "m", "coxa length");
    l.links.femur = s.number("femur", kLinkLength, "m", "femur length");
    l.links.tibia = s.number("tibia", kLinkLength, "m", "tibia length");
    s.finish();
  }
  if (robot.foot_radius > 0.5 * l.links.tibia) legs.fail("foot_radius", "the foot is wider than the tibia is long");
  {
    Section s = legs.section("joints", "joint limits and ratings (paper Tables I and III)");
    for (std::size_t k = 0; k < kJointsPerLeg; ++k) l.joints[k] = readJoint(s.section(model::kJointNames[k], "one joint"));
    s.finish();
  }
  {
    Section s = legs.section("link_masses", "mass of each link");
    for (std::size_t k = 0; k < kJointsPerLeg; ++k)
      l.link_mass[k] = s.number(model::kJointNames[k], kLinkMass, "kg", "link mass");
    s.finish();
  }
  l.link_radius = legs.number("link_radius", {0.002, 0.2}, "m", "link radius for rod inertias");
  if (l.link_radius > 0.5 * std::min(l.links.femur, l.links.tibia)) {
    legs.fail("link_radius", "a link would be thicker than it is long (femur, tibia)");
  }
  if (2.0 * l.link_radius >= l.spacing) {
    legs.fail("link_radius", "neighbouring legs, pivot_spacing apart, would overlap at their pivots");
  }
  robot.link_radius = l.link_radius;
  {
    Section s = legs.section("rows", "per row of legs (left and right are mirrored)");
    for (std::size_t r = 0; r < 3; ++r) l.rows[r] = readRow(s.section(model::kRowNames[r], "one row"));
    s.finish();
  }
  legs.finish();
  return l;
}

// Mirror the rows into six legs. Row sign: the direction that is "outwards"
// along x for that row (the middle row counts as front).
void mirrorLegs(const LegsSpec& l, model::RobotModel& robot) {
  const std::array<double, 3> row_x = {l.spacing, 0.0, -l.spacing};
  const std::array<double, 3> row_sign = {1.0, 1.0, -1.0};
  const std::array<double, 3> lengths = {l.links.coxa, l.links.femur, l.links.tibia};
  for (int i = 0; i < kNumLegs; ++i) {
    const std::size_t r = static_cast<std::size_t>(i % 3);
    const double side = model::isLeft(i) ? 1.0 : -1.0;
    auto& leg = robot.legs[static_cast<std::size_t>(i)];
    leg.id = static_cast<model::LegId>(i);
    leg.pivot = Eigen::Vector3d(row_x[r], side * l.half_width, l.pivot_z);
    leg.setMountYaw(side * (kPi / 2 - row_sign[r] * l.rows[r].mount_yaw));
    leg.links = l.links;
    leg.joints = l.joints;
    for (std::size_t k = 0; k < 3; ++k) leg.inertia[k] = rodInertia(l.link_mass[k], lengths[k], l.link_radius);
    leg.nominal_foothold =
        Eigen::Vector3d(row_x[r] + row_sign[r] * l.rows[r].foothold_splay,
                        side * (l.half_width + l.rows[r].foothold_reach), -robot.stance_height + robot.foot_radius);
  }
}

// The body carries whatever the legs do not: one number for the total mass.
void completeBody(model::RobotModel& robot, const Section& legs) {
  robot.body.mass = robot.mass.with_battery - kNumLegs * robot.legMass();
  if (!(robot.body.mass >= kMinBodyMass)) {
    std::ostringstream msg;
    msg << "six legs of " << robot.legMass() << " kg leave " << robot.body.mass << " kg of the robot's "
        << robot.mass.with_battery << " kg for the body, which needs at least " << kMinBodyMass << " kg";
    legs.fail("link_masses", msg.str());
  }
  const Eigen::Vector3d sq = robot.body.box_size.cwiseProduct(robot.body.box_size);
  robot.body.inertia = robot.body.mass / 12.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y());
}

// The robot must be able to stand and walk: every nominal foothold reachable
// inside the joint limits, the body clear of the ground, and every leg a
// workspace once its neighbours keep their buffer.
void checkStandsAndWalks(const model::RobotModel& robot, const Section& root, const Section& legs) {
  for (int i = 0; i < kNumLegs; ++i) {
    const auto& leg = robot.legs[static_cast<std::size_t>(i)];
    const auto ik = model::inverseKinematics(leg, leg.nominal_foothold);
    if (ik.status != model::IkStatus::Ok) {
      std::ostringstream msg;
      msg << "the nominal foothold of " << model::kLegNames[static_cast<std::size_t>(i)] << " ("
          << leg.nominal_foothold.transpose() << " m) is not reachable inside the joint limits ("
          << model::toString(ik.status) << ", " << ik.error << " m off); check stance.height and "
          << "legs.rows";
      legs.fail("rows", msg.str());
    }
  }
  const auto& body = robot.body;
  const double body_bottom = robot.stance_height + body.box_centre.z() - 0.5 * body.box_size.z();
  if (body_bottom < robot.foot_radius) {
    std::ostringstream msg;
    msg << "the body box reaches " << -body_bottom << " m below the ground at stance height "
        << robot.stance_height << " m";
    root.fail("body", msg.str());
  }
  const model::Capability cap = model::analyseCapability(robot);
  for (int i = 0; i < kNumLegs; ++i) {
    const auto& w = cap.workspace[static_cast<std::size_t>(i)];
    if (!(w.length() >= kMinWorkspace)) {
      std::ostringstream msg;
      msg << model::kLegNames[static_cast<std::size_t>(i)] << " has a tip workspace of " << std::max(0.0, w.length())
          << " m (at least " << kMinWorkspace << " m is needed to walk)"
          << (w.limited_by_neighbour ? ": its neighbours' buffer leaves it none" : "");
      const std::string key = w.limited_by_neighbour ? "stance.neighbour_buffer" : "legs.rows";
      throw ConfigError(root.file(), lineOfKey(root.file(), key), key, msg.str());
    }
  }
}

model::RobotModel build(Section root) {
  model::RobotModel robot;
  robot.source = root.file();
  robot.name = root.text("name", "robot name");
  robot.mass = readMass(root.section("mass", "masses of the whole robot"));
  robot.paper = readReference(root.section("reference", "the paper's overall figures, for comparison"));
  robot.actuator = readActuator(root.section("actuator", "linear series elastic actuator (paper Table II)"));
  robot.body = readBody(root.section("body", "the central body"));
  readStance(root.section("stance", "nominal standing posture"), robot);
  Section legs = root.section("legs", "leg layout, links and joints");
  const LegsSpec spec = readLegs(legs, robot);
  root.finish();
  mirrorLegs(spec, robot);
  completeBody(robot, legs);
  checkStandsAndWalks(robot, root, legs);
  return robot;
}

}  // namespace

model::RobotModel loadRobot(const std::string& path) { return build(Section::parseFile(path)); }

model::RobotModel loadRobotFromString(const std::string& text, const std::string& name) {
  return build(Section::parseString(text, name));
}

}  // namespace leggo::config
