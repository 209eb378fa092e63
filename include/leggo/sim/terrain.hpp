#pragma once
// Terrains, described in scenario files: flat ground, rough ground (seeded
// rocks and rubble as a heightfield), grass (soft, compliant contact), the
// 25 m qualification course of rock, dirt and grass segments, and a mine
// tunnel with an uneven floor and walls (straight along x, or following a
// scenario's path). The robot starts at the origin facing +x on a flat pad;
// terrain runs along +x.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "leggo/sim/terrain_features.hpp"

namespace leggo::sim {

enum class SurfaceType : unsigned char { Flat, Rock, Dirt, Grass };
const char* toString(SurfaceType s);

/// How a rock surface's rocks are shaped: rounded bumps of random height, or
/// flat-topped square blocks (a box field), each as tall as the tallest rock.
enum class RockShape : unsigned char { Round, Block };
const char* toString(RockShape s);

struct TerrainSegment {
  SurfaceType surface = SurfaceType::Flat;
  double length = 1.0;  ///< m along x
};

struct TerrainSpec {
  std::string type = "flat";       ///< flat | rough | grass | course | tunnel
  double friction = 0.9;           ///< foot-ground sliding friction
  double rock_height = 0.05;       ///< m, tallest rock (rock surfaces)
  double rock_density = 2.0;       ///< rocks per m²
  RockShape rock_shape = RockShape::Round;
  double dirt_height = 0.015;      ///< m, amplitude of dirt undulation
  double grass_softness = 0.06;    ///< s, contact time constant of grass (MuJoCo solref)
  double grass_depth = 0.03;       ///< m, how far a foot sinks into grass before firm ground
  double length = 25.0;            ///< m of terrain ahead of the start pad
  double width = 4.0;              ///< m (tunnel: between the walls)
  double wall_height = 1.5;        ///< m, tunnel walls
  /// Tunnel: the walls' centre line, world xy, when they follow a path (a
  /// scenario's); `tunnel_width` apart. Empty: along x, `width` apart.
  std::vector<Eigen::Vector2d> wall_line;
  double tunnel_width = 0.0;       ///< m between the walls that follow wall_line
  double start_pad = 1.5;          ///< m of flat ground at the start
  /// rad: the ground beyond the start pad tilted about the x axis (positive
  /// rises towards +y), the tilt growing over `kSideSlopeOnset` from the pad.
  double side_slope = 0.0;
  std::vector<TerrainSegment> segments;  ///< course: in order along x
  std::vector<TerrainFeature> features;  ///< flat: ramps, steps, stairs, boxes, in order along x
  /// The stretch of x the feature profile covers (beyond: its end levels).
  double profileBegin() const { return -10.0; }
  double profileEnd() const { return start_pad + length + 10.0; }
};

/// m of x over which a side slope's tilt grows from none to its full angle:
/// about a body length, so the feet meet a twisted, not a stepped, ground.
inline constexpr double kSideSlopeOnset = 1.0;

/// A heightfield sampled on a regular grid (MuJoCo's layout: row-major,
/// rows along y, columns along x; heights in metres above `base_z`).
struct Heightfield {
  int rows = 0, cols = 0;
  double x0 = 0, y0 = 0;   ///< centre of the field in the world
  double half_x = 0, half_y = 0;
  double base_z = 0.0;     ///< world z of height 0
  double max_height = 0.0; ///< m, largest sample
  std::vector<float> height;  ///< m, rows × cols
  double at(double x, double y) const;  ///< bilinear height, world z
};

/// The surface along x: which segment a point is on (flat outside the terrain).
SurfaceType surfaceAt(const TerrainSpec& t, double x);

/// The heightfield of a terrain (empty for "flat" without a side slope and for
/// "grass": those are planes).
Heightfield buildHeightfield(const TerrainSpec& t, std::uint64_t seed);

}  // namespace leggo::sim
