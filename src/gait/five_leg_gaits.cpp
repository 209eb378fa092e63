#include "leggo/gait/five_leg_gaits.hpp"

#include <array>

namespace leggo::gait {

std::string fiveLegGaitName(int missing_leg) {
  return "five_leg_without_" + std::string(model::kLegNames[static_cast<std::size_t>(missing_leg)]);
}

GaitSpec fiveLegGait(int missing_leg, const SwingSplit& like) {
  // Back to front on each side, left first: RL, ML, FL, RR, MR, FR.
  constexpr std::array<int, model::kNumLegs> order = {2, 1, 0, 5, 4, 3};
  GaitSpec g;
  g.name = fiveLegGaitName(missing_leg);
  g.duty_factor = 0.8;
  g.split = like;
  int k = 0;
  for (int leg : order) {
    if (leg == missing_leg) continue;
    g.offset[static_cast<std::size_t>(leg)] = k++ / 5.0;
  }
  // The missing leg: its successor's offset in the order (never walked).
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i] == missing_leg) {
      g.offset[static_cast<std::size_t>(missing_leg)] =
          g.offset[static_cast<std::size_t>(order[(i + 1) % order.size()])];
    }
  }
  return g;
}

GaitTable withFiveLegGaits(const GaitTable& table) {
  GaitTable out = table;
  const SwingSplit split = table.gaits.empty() ? SwingSplit{} : table.gaits.front().split;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (out.find(fiveLegGaitName(leg)) == nullptr) out.gaits.push_back(fiveLegGait(leg, split));
  }
  return out;
}

}  // namespace leggo::gait
