#pragma once
// Reads and validates a plant profile (config/plants/*.yaml): every number
// within its physical range, or a ConfigError naming file, line and key.

#include <string>

#include "leggo/sim/plant_profile.hpp"

namespace leggo::sim {

PlantProfile loadPlantProfile(const std::string& path);
PlantProfile loadPlantProfileFromString(const std::string& text, const std::string& name);

/// The profile a scenario gets when it names none.
std::string defaultPlantProfilePath();

}  // namespace leggo::sim
