#pragma once
// Loads the gait table (config/gaits.yaml). Throws ConfigError naming file,
// line and key for any invalid entry.

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/gait/gait_table.hpp"

namespace leggo::config {

gait::GaitTable loadGaits(const std::string& path);
gait::GaitTable loadGaitsFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
