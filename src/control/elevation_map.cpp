#include "leggo/control/elevation_map.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::control {
namespace {

int gridOf(double v, double resolution) { return static_cast<int>(std::floor(v / resolution)); }

std::size_t slotOf(int ix, int iy) {
  const auto wrap = [](int i) { return static_cast<std::size_t>(((i % kMapCells) + kMapCells) % kMapCells); };
  return wrap(iy) * kMapCells + wrap(ix);
}

const MapCell* known(const ElevationMapData& data, int ix, int iy) {
  const MapCell& c = data.cells[slotOf(ix, iy)];
  return c.hits > 0 && c.ix == ix && c.iy == iy ? &c : nullptr;
}

}  // namespace

void updateElevationMap(const ElevationMapParams& params, ElevationMapData& data, const plant::HeightScan& scan,
                        const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  if (!(params.resolution > 0.0) || !position.allFinite() || !orientation.coeffs().allFinite()) return;
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  const int n = std::clamp(scan.count, 0, plant::HeightScan::kMaxPoints);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p = position + r * scan.points[static_cast<std::size_t>(k)].cast<double>();
    if (!p.allFinite()) continue;
    const int ix = gridOf(p.x(), params.resolution), iy = gridOf(p.y(), params.resolution);
    MapCell& c = data.cells[slotOf(ix, iy)];
    if (c.ix != ix || c.iy != iy || c.hits == 0) {
      c = MapCell{ix, iy, static_cast<float>(p.z()), 1};
      continue;
    }
    if (c.hits < kMaxHits) ++c.hits;
    c.height += (static_cast<float>(p.z()) - c.height) / static_cast<float>(c.hits);
  }
  data.stamp = scan.stamp;
  ++data.scans;
}

bool elevationAt(const ElevationMapParams& params, const ElevationMapData& data, double x, double y, double& height) {
  if (!(params.resolution > 0.0) || !std::isfinite(x) || !std::isfinite(y)) return false;
  const MapCell* c = known(data, gridOf(x, params.resolution), gridOf(y, params.resolution));
  if (c == nullptr) return false;
  height = static_cast<double>(c->height);
  return true;
}

bool highestAlong(const ElevationMapParams& params, const ElevationMapData& data, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b, double& height) {
  if (!(params.resolution > 0.0) || !a.allFinite() || !b.allFinite()) return false;
  // Samples at a third of a cell: every cell the line crosses is sampled
  // (a line cuts a cell's corner over less than that only where the next
  // sample is in a neighbour it also crosses). Bounded: a line longer than
  // the map has no more to say than the map.
  const double length = std::min((b - a).norm(), kMapCells * params.resolution);
  const int steps = std::max(1, static_cast<int>(std::ceil(3.0 * length / params.resolution)));
  bool any = false;
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
    double h = 0.0;
    if (elevationAt(params, data, p.x(), p.y(), h)) {
      height = any ? std::max(height, h) : h;
      any = true;
    }
  }
  return any;
}

bool flatAround(const ElevationMapParams& params, const ElevationMapData& data, const Eigen::Vector2d& at,
                const Eigen::Vector2d& way, double margin, double step) {
  double centre = 0.0;
  if (!elevationAt(params, data, at.x(), at.y(), centre)) return false;
  const Eigen::Vector2d across(-way.y(), way.x());
  const std::array<Eigen::Vector2d, 6> around = {way * margin,   -way * margin,          across * margin,
                                                 -across * margin, way * (0.5 * margin), -way * (0.5 * margin)};
  for (const Eigen::Vector2d& offset : around) {
    double h = 0.0;
    const Eigen::Vector2d p = at + offset;
    if (elevationAt(params, data, p.x(), p.y(), h) && std::abs(h - centre) > step) return false;
  }
  return true;
}

}  // namespace leggo::control
