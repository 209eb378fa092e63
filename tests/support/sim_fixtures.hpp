#pragma once
// Simulator options on a shipped plant profile, for tests that build a
// Simulator directly (a default-constructed PlantProfile holds no values).
#include <string>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::test {

/// SimOptions on config/plants/<profile>.yaml at the shipped controller's
/// control rate, everything else default.
inline sim::SimOptions simOptions(const std::string& profile = "ideal") {
  sim::SimOptions o;
  o.control_rate = controllerConfig().control_rate;
  o.plant = sim::loadPlantProfile(sourcePath("config/plants/" + profile + ".yaml"));
  return o;
}

}  // namespace leggo::test
