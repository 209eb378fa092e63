#include "leggo/sim/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "leggo/config/robot_urdf.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace leggo::sim {
namespace {

std::ostream& vec(std::ostream& o, const Eigen::Vector3d& v) { return o << v.x() << ' ' << v.y() << ' ' << v.z(); }

void legMjcf(std::ostream& x, const model::RobotModel& robot, int i, const ModelOptions& opt) {
  const auto& leg = robot.legs[static_cast<std::size_t>(i)];
  const std::array<double, 3> len = {leg.links.coxa, leg.links.femur, leg.links.tibia};
  const double r = 0.5 * robot.foot_radius;  // link capsules thinner than the foot
  const char* contact = opt.leg_collisions ? "contype='4' conaffinity='5'" : "contype='4' conaffinity='1'";
  x << "<body name='" << model::kLegNames[static_cast<std::size_t>(i)] << "_coxa' pos='";
  vec(x, leg.pivot) << "' euler='0 0 " << leg.mountYaw() << "'>";
  for (int k = 0; k < 3; ++k) {
    const auto& in = leg.inertia[static_cast<std::size_t>(k)];
    const auto& lim = leg.joints[static_cast<std::size_t>(k)];
    if (k > 0) x << "<body name='" << config::jointName(i, k) << "' pos='" << len[static_cast<std::size_t>(k - 1)] << " 0 0'>";
    x << "<inertial pos='";
    vec(x, in.com) << "' mass='" << in.mass << "' diaginertia='";
    vec(x, in.inertia) << "'/>";
    x << "<joint name='" << config::jointName(i, k) << "' type='hinge' axis='" << config::kJointAxes[k] << "' range='" << lim.min << ' '
      << lim.max << "' damping='" << opt.joint_damping << "' frictionloss='" << opt.joint_frictionloss << "' armature='" << robot.actuator.armature << "'/>";
    const double end = k == 2 ? len[2] - robot.foot_radius : len[static_cast<std::size_t>(k)];
    x << "<geom name='" << config::jointName(i, k) << "_link' type='capsule' fromto='0 0 0 " << end << " 0 0' size='" << r
      << "' mass='0' " << contact << "/>";
    // The printed link as it looks (for video only: no contact, no mass).
    x << "<geom type='capsule' fromto='0 0 0 " << end << " 0 0' size='" << 0.6 * robot.link_radius
      << "' mass='0' contype='0' conaffinity='0' rgba='.75 .72 .65 1'/>";
  }
  const std::string name(model::kLegNames[static_cast<std::size_t>(i)]);
  x << "<geom name='" << name << "_foot' type='sphere' pos='" << len[2] << " 0 0' size='" << robot.foot_radius
    << "' mass='0' " << contact << " condim='3'/>";
  x << "<site name='" << name << "_tip' pos='" << len[2] << " 0 0'/>";
  x << "</body></body></body>";
}

// Ramps, steps and stairs as static boxes from the floor (`lowest`) up to the
// profile; a ramp's top face is a box tilted to lie exactly on its slope.
// On a heightfield terrain the field carries the profile (terrain.cpp), and
// only the boxes are geoms here.
void featuresMjcf(std::ostream& x, const TerrainSpec& terrain, const std::vector<ProfilePiece>& profile, double lowest,
                  bool with_profile) {
  const double half_w = 0.5 * terrain.width;
  constexpr double kRampThickness = 0.2;  // m, below the slope (perpendicular)
  auto box = [&](double cx, double cy, double cz, double hx, double hy, double hz) {
    x << "<geom type='box' material='feature' contype='1' conaffinity='1' pos='" << cx << ' ' << cy << ' ' << cz
      << "' size='" << hx << ' ' << hy << ' ' << hz << "'/>";
  };
  for (const auto& p : with_profile ? profile : std::vector<ProfilePiece>{}) {
    const double base = std::min(p.z0, p.z1);
    if (base > lowest + 1e-9) box(0.5 * (p.x0 + p.x1), 0.0, 0.5 * (lowest + base), 0.5 * (p.x1 - p.x0), half_w,
                                  0.5 * (base - lowest));
    if (p.z1 != p.z0) {
      const double a = std::atan2(p.z1 - p.z0, p.x1 - p.x0);
      const double cx = 0.5 * (p.x0 + p.x1) + 0.5 * kRampThickness * std::sin(a);
      const double cz = 0.5 * (p.z0 + p.z1) - 0.5 * kRampThickness * std::cos(a);
      x << "<geom type='box' material='feature' contype='1' conaffinity='1' pos='" << cx << " 0 " << cz
        << "' euler='0 " << -a << " 0' size='" << 0.5 * std::hypot(p.x1 - p.x0, p.z1 - p.z0) << ' ' << half_w << ' '
        << 0.5 * kRampThickness << "'/>";
    }
  }
  for (const auto& f : terrain.features) {
    if (f.kind != FeatureKind::Box) continue;
    const double z = profileLevel(profile, f.at);
    box(f.at, f.y, z + 0.5 * f.size.z(), 0.5 * f.size.x(), 0.5 * f.size.y(), 0.5 * f.size.z());
  }
}

}  // namespace

void applyPlant(const PlantProfile& plant, ModelOptions& options) {
  options.timestep = 1.0 / plant.physics_rate;
  options.joint_damping = plant.joint_viscous;
  options.joint_frictionloss = plant.joint_coulomb;
  options.ground_timeconst = plant.ground_time_constant;
  options.impratio = plant.ground_impratio;
}

namespace {

// A tunnel's walls along its centre line (the path's, or straight along x
// over the whole terrain, `width` apart): each side the line offset by half
// the tunnel's width (mitred at the bends, so the inner faces meet), one box
// per segment, from below the lowest ground to the wall's height above the
// highest level along it. The first on the left is named for the follow
// camera (follow_camera.hpp), every one for the wall-contact truth
// (simulator.cpp: names that start with tunnel_wall).
void tunnelWalls(std::ostream& x, const TerrainSpec& terrain, const std::vector<ProfilePiece>& profile,
                 double lowest) {
  constexpr double kThickness = 0.2;  // m
  const bool along_x = terrain.wall_line.empty();
  const std::vector<Eigen::Vector2d> straight = {{-1.0, 0.0}, {terrain.start_pad + terrain.length + 1.0, 0.0}};
  const auto& line = along_x ? straight : terrain.wall_line;
  const double width = along_x ? terrain.width : terrain.tunnel_width;
  const std::size_t n = line.size();
  auto normal = [&](std::size_t i) {  // left normal of segment i → i + 1
    const Eigen::Vector2d d = (line[i + 1] - line[i]).normalized();
    return Eigen::Vector2d(-d.y(), d.x());
  };
  for (double side : {1.0, -1.0}) {
    std::vector<Eigen::Vector2d> edge(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = normal(i == 0 ? 0 : i - 1), b = normal(i + 1 < n ? i : n - 2);
      const Eigen::Vector2d mitre = (a + b).normalized();
      edge[i] = line[i] + side * (0.5 * width / mitre.dot(a)) * mitre;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Eigen::Vector2d along = edge[i + 1] - edge[i];
      const Eigen::Vector2d centre = 0.5 * (edge[i] + edge[i + 1]) + side * 0.5 * kThickness * normal(i);
      double top = lowest;
      for (double f = 0.0; f <= 1.0; f += 0.125) top = std::max(top, profileLevel(profile, (edge[i] + f * along).x()));
      top += terrain.wall_height;
      const double bottom = lowest - 0.2;
      std::string name = side > 0 ? "tunnel_wall_left" : "tunnel_wall_right";
      if (i > 0) name += "_" + std::to_string(i);
      x << "<geom name='" << name << "' type='box' pos='" << centre.x() << ' ' << centre.y() << ' '
        << 0.5 * (top + bottom) << "' euler='0 0 " << std::atan2(along.y(), along.x()) << "' size='"
        << 0.5 * along.norm() << ' ' << 0.5 * kThickness << ' ' << 0.5 * (top - bottom)
        << "' rgba='.5 .45 .4 1' contype='1' conaffinity='1'/>";
    }
  }
}

// The ground: a plane everywhere (under the heightfield too, as a floor),
// the features, the heightfield, a course's grass, a tunnel's walls. Returns
// the lowest ground level, m.
double groundMjcf(std::ostream& x, const TerrainSpec& terrain, const Heightfield& field) {
  x << "<geom name='floor' type='plane' size='0 0 1' material='" << (terrain.type == "grass" ? "grass" : "ground")
    << "' contype='1' conaffinity='1'";
  if (terrain.type == "grass") {
    x << " solref='" << terrain.grass_softness << " 1' solimp='0.7 0.95 " << terrain.grass_depth << "'";
  }
  const auto profile = groundProfile(terrain.features, terrain.profileBegin(), terrain.profileEnd());
  double lowest = 0.0;
  for (const auto& p : profile) lowest = std::min({lowest, p.z0, p.z1});
  x << " pos='0 0 " << (field.rows > 0 ? field.base_z - 0.001 : lowest) << "'/>";
  if (!terrain.features.empty()) featuresMjcf(x, terrain, profile, lowest, field.rows == 0);
  if (field.rows > 0) {
    x << "<geom name='terrain' type='hfield' hfield='terrain' pos='" << field.x0 << ' ' << field.y0 << ' '
      << field.base_z << "' material='rock' contype='1' conaffinity='1'/>";
  }
  // Grass segments of a course: soft slabs whose top is the firm ground's level.
  if (terrain.type == "course") {
    double start = terrain.start_pad;
    for (const auto& seg : terrain.segments) {
      if (seg.surface == SurfaceType::Grass) {
        x << "<geom type='box' pos='" << start + 0.5 * seg.length << " 0 " << -0.5 * terrain.grass_depth
          << "' size='" << 0.5 * seg.length << ' ' << 0.5 * terrain.width << ' ' << 0.5 * terrain.grass_depth
          << "' material='grass' contype='1' conaffinity='1' solref='" << terrain.grass_softness
          << " 1' solimp='0.7 0.95 " << terrain.grass_depth << "'/>";
      }
      start += seg.length;
    }
  }
  if (terrain.type == "tunnel") tunnelWalls(x, terrain, profile, lowest);

  return lowest;
}

// The robot's body (with the payload, the IMU site, the follow camera) and its legs.
void robotMjcf(std::ostream& x, const model::RobotModel& robot, const ModelOptions& opt) {
  const bool payload_at_com = opt.payload_position.isZero();
  const double mass = robot.body.mass + (payload_at_com ? opt.payload : 0.0);
  // Standing with its feet on the ground.
  x << "<body name='body' pos='0 0 " << robot.stance_height << "'><freejoint name='root'/>"
    << "<inertial pos='";
  vec(x, robot.body.com) << "' mass='" << mass << "' diaginertia='";
  vec(x, robot.body.inertia * (mass / robot.body.mass)) << "'/>";
  if (opt.payload > 0.0 && !payload_at_com) {
    // assumed: a compact sensor box, 0.2 m a side, fixed to the body.
    const double i = opt.payload * 0.2 * 0.2 / 6.0;
    x << "<body name='payload' pos='";
    vec(x, opt.payload_position) << "'><inertial pos='0 0 0' mass='" << opt.payload << "' diaginertia='" << i << ' '
                                 << i << ' ' << i << "'/><geom type='box' size='.1 .1 .1' mass='0' contype='0' "
                                 << "conaffinity='0' rgba='.8 .5 .1 1'/></body>";
  }
  x << "<geom name='body' type='box' pos='";
  vec(x, robot.body.box_centre) << "' size='";
  vec(x, 0.5 * robot.body.box_size) << "' mass='0' rgba='.2 .3 .45 1' contype='2' conaffinity='1'/>";
  x << "<site name='imu' pos='";
  vec(x, robot.body.com) << "'/>";
  x << "<camera name='follow' mode='trackcom' pos='-2.2 -2.6 1.6' xyaxes='0.76 -0.65 0 0.3 0.35 0.89'/>";
  for (int i = 0; i < model::kNumLegs; ++i) legMjcf(x, robot, i, opt);
}

// `stand`: every foot at its nominal foothold, the lowest on the ground.
void standingKeyframe(std::ostream& x, const model::RobotModel& robot, double lowest) {
  double lowest_tip = 1e9;  // m, body frame
  std::ostringstream joints;
  joints << std::setprecision(17);
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = robot.legs[static_cast<std::size_t>(i)];
    const model::IkResult ik = model::inverseKinematics(leg, leg.nominal_foothold);
    joints << ' ' << ik.q[0] << ' ' << ik.q[1] << ' ' << ik.q[2];
    lowest_tip = std::min(lowest_tip, model::tipPosition(leg, ik.q).z());
  }
  // 0.1 mm into the ground, as the simulator starts: every foot in contact from the first step.
  x << "<keyframe><key name='stand' qpos='0 0 " << lowest + robot.foot_radius - lowest_tip - 1e-4 << " 1 0 0 0" << joints.str()
    << "'/></keyframe>";
}

}  // namespace

std::string buildMjcf(const model::RobotModel& robot, const TerrainSpec& terrain, const Heightfield& field,
                      const ModelOptions& opt) {
  if (!(opt.timestep > 0.0) || !(opt.ground_timeconst > 0.0)) {
    throw std::invalid_argument("buildMjcf: ModelOptions without a physics step or ground time constant "
                                "(set them from a plant profile with applyPlant)");
  }
  std::ostringstream x;
  x << std::setprecision(opt.standalone ? 12 : 17);  // an export for people to read; the simulator's exact
  x << "<mujoco model='" << robot.name << "'>"
    << "<compiler angle='radian' autolimits='true'/>"
    << "<option timestep='" << opt.timestep << "' gravity='0 0 " << -model::kGravity
    << "' integrator='Euler' impratio='" << opt.impratio << "'/>"
    << "<size njmax='4000' nconmax='800'/>"
    << "<visual><global offwidth='1280' offheight='720'/><quality shadowsize='0'/></visual>"
    << "<default><geom solref='" << opt.ground_timeconst << " 1' friction='" << terrain.friction
    << " 0.005 0.0001'/></default>"
    << "<asset>";
  // Visual only (no physics reads them): checkers of 1 m squares (a 2 m
  // texture of 2 × 2) with contrast, so that the ground moves past in a
  // video and its squares measure the distance; rocks and grass in colours
  // of their own.
  auto checker = [&x](const char* material, const char* texture, const char* colours, const char* extra) {
    x << "<texture name='" << texture << "' type='2d' builtin='checker' " << colours << " width='512' height='512'"
      << extra << "/><material name='" << material << "' texture='" << texture
      << "' texrepeat='0.5 0.5' texuniform='true' reflectance='0'/>";
  };
  checker("ground", "grid", "rgb1='.68 .66 .6' rgb2='.42 .41 .38'", " mark='edge' markrgb='.3 .3 .28'");
  checker("rock", "stone", "rgb1='.62 .5 .38' rgb2='.5 .4 .3'", "");
  checker("grass", "turf", "rgb1='.33 .6 .28' rgb2='.25 .47 .21'", "");
  if (field.rows > 0) {
    x << "<hfield name='terrain' nrow='" << field.rows << "' ncol='" << field.cols << "' size='" << field.half_x << ' '
      << field.half_y << ' ' << std::max(field.max_height, 1e-3) << " 0.2'/>";
  }
  // Checkered like the ground, a shade warmer, so that slopes and risers read in a video.
  x << "<material name='feature' texture='grid' texrepeat='2 2' texuniform='true' rgba='1 .92 .8 1'/>";
  x << "</asset><worldbody>"
    // A sun low enough that a rock's sides are shaded apart from its top.
    << "<light name='sun' pos='0 0 6' dir='0.45 0.35 -0.8' directional='true' castshadow='false'/>";
  const double lowest = groundMjcf(x, terrain, field);
  robotMjcf(x, robot, opt);
  x << "</body></worldbody>";
  // A leg's coxa and tibia never touch; keep MuJoCo from testing it.
  x << "<contact>";
  for (int i = 0; i < model::kNumLegs; ++i)
    x << "<exclude body1='" << config::jointName(i, 0) << "' body2='" << config::jointName(i, 2) << "'/>";
  x << "</contact>";
  x << "<sensor><framequat name='imu_quat' objtype='site' objname='imu'/><gyro name='imu_gyro' site='imu'/>"
    << "<accelerometer name='imu_accel' site='imu'/>";
  if (opt.standalone) {
    for (int i = 0; i < model::kNumLegs; ++i)
      for (int k = 0; k < 3; ++k)
        x << "<jointpos name='" << config::jointName(i, k) << "_pos' joint='" << config::jointName(i, k) << "'/><jointvel name='"
          << config::jointName(i, k) << "_vel' joint='" << config::jointName(i, k) << "'/>";
  }
  x << "</sensor>";
  if (opt.standalone) {
    x << "<actuator>";
    for (int i = 0; i < model::kNumLegs; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double peak = robot.legs[static_cast<std::size_t>(i)].joints[static_cast<std::size_t>(k)].peak_torque;
        x << "<motor name='" << config::jointName(i, k) << "_motor' joint='" << config::jointName(i, k) << "' gear='1' ctrlrange='"
          << -peak << ' ' << peak << "'/>";
      }
    }
    x << "</actuator>";
    standingKeyframe(x, robot, lowest);
  }
  x << "</mujoco>";
  return opt.standalone ? indentXml(x.str()) : x.str();
}

std::string indentXml(const std::string& xml) {
  std::string out;
  int depth = 0;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) break;
    const std::string tag = xml.substr(pos, end - pos + 1);
    const bool closing = tag.rfind("</", 0) == 0;
    const bool declaration = tag.rfind("<?", 0) == 0 || tag.rfind("<!", 0) == 0;
    const bool self_closing = tag.size() >= 2 && tag[tag.size() - 2] == '/';
    if (closing) --depth;
    out.append(static_cast<std::size_t>(2 * std::max(depth, 0)), ' ');
    out += tag;
    out += '\n';
    if (!closing && !self_closing && !declaration) ++depth;
    pos = end + 1;
  }
  return out;
}

}  // namespace leggo::sim
