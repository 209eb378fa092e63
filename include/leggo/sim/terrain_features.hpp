#pragma once
// Geometric features on flat ground, along the walking direction +x: ramps
// up and down, steps, stairs, and boxes. Ramps, steps and stairs change the
// ground's level from where they start on, cumulatively (a ramp up and a
// ramp down of the same angle and length return to the start's level); a
// box stands on the level under its centre. MuJoCo gets them as static box
// geoms; the same pieces answer groundHeight(), so the simulator's
// "height above ground" and MuJoCo's contact surfaces agree exactly.

#include <Eigen/Core>
#include <vector>

namespace leggo::sim {

enum class FeatureKind { Ramp, Step, Stairs, Box };

struct TerrainFeature {
  FeatureKind kind = FeatureKind::Step;
  double at = 0.0;      ///< m, x where it starts (box: its centre)
  double length = 0.0;  ///< m along x (ramp)
  double angle = 0.0;   ///< rad (ramp; positive climbs)
  double height = 0.0;  ///< m (step: change of level, signed)
  double rise = 0.0;    ///< m per stair, signed
  double run = 0.0;     ///< m per stair
  int count = 0;        ///< stairs
  double y = 0.0;       ///< m, box centre
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< m, box extent
  /// x where the ground's level stops changing.
  double end() const;
};

/// A stretch of the ground profile: from x0 to x1, level z0 to z1 (linear).
struct ProfilePiece {
  double x0 = 0.0, x1 = 0.0, z0 = 0.0, z1 = 0.0;
};

/// The level along x from `x_begin` to `x_end`, features in order of `at`.
std::vector<ProfilePiece> groundProfile(const std::vector<TerrainFeature>& features, double x_begin, double x_end);

/// The level of the profile at x (beyond it: its end levels).
double profileLevel(const std::vector<ProfilePiece>& profile, double x);

/// The top of the highest box over (x, y), or −∞ where there is none.
double boxTop(const std::vector<TerrainFeature>& features, const std::vector<ProfilePiece>& profile, double x, double y);

/// Ground height at (x, y) over the profile and boxes (`width`: the band the
/// profile covers, centred on y = 0; outside it the level is 0).
double featureHeight(const std::vector<TerrainFeature>& features, const std::vector<ProfilePiece>& profile, double width,
                     double x, double y);

}  // namespace leggo::sim
