#pragma once
// The gaits a robot can walk, loaded from config/gaits.yaml.

#include <string_view>
#include <vector>

#include "leggo/gait/gait_spec.hpp"

namespace leggo::gait {

struct GaitTable {
  std::vector<GaitSpec> gaits;

  /// nullptr when no gait has that name.
  const GaitSpec* find(std::string_view name) const {
    for (const auto& g : gaits)
      if (g.name == name) return &g;
    return nullptr;
  }
  int indexOf(const GaitSpec* g) const { return g == nullptr ? -1 : static_cast<int>(g - gaits.data()); }
};

}  // namespace leggo::gait
