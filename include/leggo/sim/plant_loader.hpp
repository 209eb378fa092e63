#pragma once
// Reads and validates a plant profile (config/plants/*.yaml): every number
// within its physical range, or a ConfigError naming file, line and key.

#include <string>

#include "leggo/config/overrides.hpp"
#include "leggo/sim/plant_profile.hpp"

namespace leggo::sim {

/// With `overrides` (a scenario's plant_overrides) set over the file's
/// values; an error at an overridden key names the override's file and line.
PlantProfile loadPlantProfile(const std::string& path, const config::Overrides& overrides = {});
PlantProfile loadPlantProfileFromString(const std::string& text, const std::string& name);

/// The profile a scenario gets when it names none.
std::string defaultPlantProfilePath();

}  // namespace leggo::sim
