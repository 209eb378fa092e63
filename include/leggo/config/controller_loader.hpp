#pragma once
// Loads controller parameters (config/controller.yaml).

#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/locomotion/locomotion_params.hpp"

namespace leggo::config {

struct ControllerConfig {
  locomotion::LocomotionParams locomotion;
};

ControllerConfig loadController(const std::string& path);
ControllerConfig loadControllerFromString(const std::string& text, const std::string& name);

}  // namespace leggo::config
