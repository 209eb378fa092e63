#include "leggo/sim/terrain.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace leggo::sim {

const char* toString(SurfaceType s) {
  switch (s) {
    case SurfaceType::Flat: return "flat";
    case SurfaceType::Rock: return "rock";
    case SurfaceType::Dirt: return "dirt";
    case SurfaceType::Grass: return "grass";
  }
  return "unknown";
}

const char* toString(RockShape s) {
  switch (s) {
    case RockShape::Round: return "round";
    case RockShape::Block: return "block";
  }
  return "unknown";
}

SurfaceType surfaceAt(const TerrainSpec& t, double x) {
  if (x < t.start_pad) return SurfaceType::Flat;
  if (t.type == "rough" || t.type == "tunnel") return x < t.start_pad + t.length ? SurfaceType::Rock : SurfaceType::Flat;
  if (t.type == "grass") return SurfaceType::Grass;
  if (t.type != "course") return SurfaceType::Flat;
  double start = t.start_pad;
  for (const auto& seg : t.segments) {
    if (x < start + seg.length) return seg.surface;
    start += seg.length;
  }
  return SurfaceType::Flat;
}

double Heightfield::at(double x, double y) const {
  if (rows < 2 || cols < 2) return base_z;
  const double u = std::clamp((x - (x0 - half_x)) / (2 * half_x) * (cols - 1), 0.0, cols - 1.0);
  const double v = std::clamp((y - (y0 - half_y)) / (2 * half_y) * (rows - 1), 0.0, rows - 1.0);
  const int c = std::min(static_cast<int>(u), cols - 2), r = std::min(static_cast<int>(v), rows - 2);
  const double fu = u - c, fv = v - r;
  auto h = [&](int rr, int cc) { return static_cast<double>(height[static_cast<std::size_t>(rr * cols + cc)]); };
  return base_z + (1 - fv) * ((1 - fu) * h(r, c) + fu * h(r, c + 1)) + fv * ((1 - fu) * h(r + 1, c) + fu * h(r + 1, c + 1));
}

namespace {

constexpr double kResolution = 0.04;  // m between samples: a foot is 5 cm across

double columnX(const Heightfield& hf, int c) { return hf.x0 - hf.half_x + 2 * hf.half_x * c / (hf.cols - 1); }
double rowY(const Heightfield& hf, int r) { return hf.y0 - hf.half_y + 2 * hf.half_y * r / (hf.rows - 1); }

// Whether (dx, dy) from a rock's centre is on it, and its height there over
// the firm ground: a half-ellipsoid of `radius` and `peak`, or a square block
// of half-side `radius` turned by `yaw`, `peak` tall.
double rockHeightAt(RockShape shape, double dx, double dy, double radius, double peak, double yaw) {
  if (shape == RockShape::Block) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const bool on = std::abs(c * dx + s * dy) <= radius && std::abs(-s * dx + c * dy) <= radius;
    return on ? peak : -1.0;
  }
  const double d = std::hypot(dx, dy) / radius;
  return d < 1.0 ? peak * std::sqrt(1.0 - d * d) : -1.0;
}

// Rocks: rounded bumps or blocks of random size, seeded, on rock surfaces.
// A round rock's height is drawn too; a block is as tall as the tallest rock.
void addRocks(const TerrainSpec& t, double x_start, double x_end, float firm, std::mt19937_64& rng, Heightfield& hf) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto xOf = [&](int c) { return columnX(hf, c); };
  auto yOf = [&](int r) { return rowY(hf, r); };
  const double area = (x_end - x_start) * t.width;
  const int rocks = static_cast<int>(t.rock_density * area);
  const bool blocks = t.rock_shape == RockShape::Block;
  for (int k = 0; k < rocks; ++k) {
    const double cx = x_start + unit(rng) * (x_end - x_start);
    const double cy = hf.y0 - hf.half_y + unit(rng) * 2 * hf.half_y;
    const double radius = 0.05 + 0.2 * unit(rng);
    const double drawn = t.rock_height * (0.3 + 0.7 * unit(rng));  // drawn for blocks too: one sequence per rock
    const double peak = blocks ? t.rock_height : drawn;
    const double yaw = blocks ? 0.5 * model::kPi * unit(rng) : 0.0;  // a square repeats every quarter turn
    if (surfaceAt(t, cx) != SurfaceType::Rock) continue;
    const double reach = blocks ? std::sqrt(2.0) * radius : radius;  // a block's corner
    const int c0 = std::max(0, static_cast<int>((cx - reach - (hf.x0 - hf.half_x)) / kResolution));
    const int c1 = std::min(hf.cols - 1, static_cast<int>((cx + reach - (hf.x0 - hf.half_x)) / kResolution) + 1);
    const int r0 = std::max(0, static_cast<int>((cy - reach - (hf.y0 - hf.half_y)) / kResolution));
    const int r1 = std::min(hf.rows - 1, static_cast<int>((cy + reach - (hf.y0 - hf.half_y)) / kResolution) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double above = rockHeightAt(t.rock_shape, xOf(c) - cx, yOf(r) - cy, radius, peak, yaw);
        if (above < 0.0 || surfaceAt(t, xOf(c)) != SurfaceType::Rock) continue;
        auto& h = hf.height[static_cast<std::size_t>(r * hf.cols + c)];
        h = std::max(h, firm + static_cast<float>(above));
      }
    }
  }
}

// The side slope's share of its full tilt at x: 0 on the start pad, 1 from
// kSideSlopeOnset beyond it.
double sideSlopeShare(const TerrainSpec& t, double x) { return std::clamp((x - t.start_pad) / kSideSlopeOnset, 0.0, 1.0); }

// A side slope tilts every sample about the x axis, by its share of the
// tilt at its x; the base moves down to the lowest sample, as for features.
void addSideSlope(const TerrainSpec& t, Heightfield& hf) {
  float lowest = 0.0f;
  for (int r = 0; r < hf.rows; ++r) {
    for (int c = 0; c < hf.cols; ++c) {
      auto& h = hf.height[static_cast<std::size_t>(r * hf.cols + c)];
      h += static_cast<float>(rowY(hf, r) * std::tan(t.side_slope) * sideSlopeShare(t, columnX(hf, c)));
      lowest = std::min(lowest, h);
    }
  }
  for (float& h : hf.height) h -= lowest;
  hf.base_z += static_cast<double>(lowest);
}

// Ramps, steps and stairs raise or lower everything above (rocks ride on
// the slope); the field's base moves down to the lowest level so that every
// sample stays at or above it, as MuJoCo needs.
void addFeatures(const TerrainSpec& t, Heightfield& hf) {
  auto xOf = [&](int c) { return columnX(hf, c); };
  const auto profile = groundProfile(t.features, t.profileBegin(), t.profileEnd());
  double lowest = 0.0;
  for (const auto& p : profile) lowest = std::min({lowest, p.z0, p.z1});
  for (int c = 0; c < hf.cols; ++c) {
    const float level = static_cast<float>(profileLevel(profile, xOf(c)) - lowest);
    for (int r = 0; r < hf.rows; ++r) hf.height[static_cast<std::size_t>(r * hf.cols + c)] += level;
  }
  hf.base_z += lowest;
}

}  // namespace

Heightfield buildHeightfield(const TerrainSpec& t, std::uint64_t seed) {
  Heightfield hf;
  if ((t.type == "flat" && t.side_slope == 0.0) || t.type == "grass") return hf;
  const double x_start = -1.0, x_end = t.start_pad + t.length + 2.0;
  hf.half_x = 0.5 * (x_end - x_start);
  hf.half_y = 0.5 * t.width;
  hf.x0 = 0.5 * (x_start + x_end);
  hf.y0 = 0.0;
  hf.cols = static_cast<int>(std::ceil(2 * hf.half_x / kResolution)) + 1;
  hf.rows = static_cast<int>(std::ceil(2 * hf.half_y / kResolution)) + 1;
  // Grass lies lower than firm ground by its depth: a soft plane sits on top.
  hf.base_z = t.type == "course" ? -t.grass_depth : 0.0;
  const float firm = static_cast<float>(t.type == "course" ? t.grass_depth : 0.0);
  hf.height.assign(static_cast<std::size_t>(hf.rows * hf.cols), firm);

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto xOf = [&](int c) { return columnX(hf, c); };
  auto yOf = [&](int r) { return rowY(hf, r); };

  // Dirt: a gentle random undulation (sum of a few sine waves).
  std::array<double, 8> kx{}, ky{}, ph{};
  for (std::size_t k = 0; k < kx.size(); ++k) {
    kx[k] = 2 * model::kPi * (0.3 + 1.5 * unit(rng));
    ky[k] = 2 * model::kPi * (0.3 + 1.5 * unit(rng));
    ph[k] = 2 * model::kPi * unit(rng);
  }
  for (int r = 0; r < hf.rows; ++r) {
    for (int c = 0; c < hf.cols; ++c) {
      const double x = xOf(c), y = yOf(r);
      const SurfaceType s = surfaceAt(t, x);
      auto& h = hf.height[static_cast<std::size_t>(r * hf.cols + c)];
      if (s == SurfaceType::Grass) {
        h = 0.0f;
      } else if (s == SurfaceType::Dirt || (s == SurfaceType::Rock && t.type == "tunnel")) {
        double z = 0;
        for (std::size_t k = 0; k < kx.size(); ++k) z += std::sin(kx[k] * x + ph[k]) * std::cos(ky[k] * y);
        h = firm + static_cast<float>(t.dirt_height * (0.5 + 0.5 * z / kx.size()));
      }
    }
  }

  addRocks(t, x_start, x_end, firm, rng, hf);
  if (!t.features.empty()) addFeatures(t, hf);
  if (t.side_slope != 0.0) addSideSlope(t, hf);
  for (float h : hf.height) hf.max_height = std::max(hf.max_height, static_cast<double>(h));
  return hf;
}

}  // namespace leggo::sim
