#pragma once
// Loads controller parameters (config/controller.yaml). Throws ConfigError
// naming file, line and key for any invalid value.

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/control/controller_params.hpp"

namespace leggo::config {

using ControllerConfig = control::ControllerParams;

ControllerConfig loadController(const std::string& path);
ControllerConfig loadControllerFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
