#include "leggo/sim/terrain_features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leggo::sim {

double TerrainFeature::end() const {
  switch (kind) {
    case FeatureKind::Ramp: return at + length;
    case FeatureKind::Stairs: return at + run * count;
    case FeatureKind::Step:
    case FeatureKind::Box: return at;
  }
  return at;
}

std::vector<ProfilePiece> groundProfile(const std::vector<TerrainFeature>& features, double x_begin, double x_end) {
  std::vector<ProfilePiece> out;
  double x = x_begin, z = 0.0;
  auto flatTo = [&](double x1) {
    if (x1 > x) out.push_back({x, x1, z, z});
    x = std::max(x, x1);
  };
  for (const auto& f : features) {
    switch (f.kind) {
      case FeatureKind::Box: break;  // stands on the profile, does not change it
      case FeatureKind::Step:
        flatTo(f.at);
        z += f.height;
        break;
      case FeatureKind::Ramp: {
        flatTo(f.at);
        const double z1 = z + f.length * std::tan(f.angle);
        out.push_back({x, x + f.length, z, z1});
        x += f.length;
        z = z1;
        break;
      }
      case FeatureKind::Stairs:
        flatTo(f.at);
        for (int k = 0; k < f.count; ++k) {
          z += f.rise;  // each stair's riser stands at its start
          out.push_back({x, x + f.run, z, z});
          x += f.run;
        }
        break;
    }
  }
  flatTo(x_end);
  return out;
}

double profileLevel(const std::vector<ProfilePiece>& profile, double x) {
  for (const auto& p : profile) {
    if (x >= p.x0 && x < p.x1) return p.z0 + (p.z1 - p.z0) * (x - p.x0) / (p.x1 - p.x0);
  }
  return profile.empty() ? 0.0 : (x < profile.front().x0 ? profile.front().z0 : profile.back().z1);
}

double boxTop(const std::vector<TerrainFeature>& features, const std::vector<ProfilePiece>& profile, double x, double y) {
  double z = -std::numeric_limits<double>::infinity();
  for (const auto& f : features) {
    if (f.kind != FeatureKind::Box) continue;
    if (std::abs(x - f.at) <= 0.5 * f.size.x() && std::abs(y - f.y) <= 0.5 * f.size.y()) {
      z = std::max(z, profileLevel(profile, f.at) + f.size.z());
    }
  }
  return z;
}

double featureHeight(const std::vector<TerrainFeature>& features, const std::vector<ProfilePiece>& profile, double width,
                     double x, double y) {
  const double level = std::abs(y) <= 0.5 * width ? profileLevel(profile, x) : 0.0;
  return std::max(level, boxTop(features, profile, x, y));
}

}  // namespace leggo::sim
