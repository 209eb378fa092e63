#pragma once
// The shipped gait table and controller parameters, loaded once per binary.
#include <stdexcept>
#include <string>

#include "bruce.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"

namespace leggo::test {

inline const gait::GaitTable& gaitTable() {
  static const gait::GaitTable table = config::loadGaits(sourcePath("config/gaits.yaml"));
  return table;
}

/// A gait of a table by name; throws (failing the test) when it is missing.
inline const gait::GaitSpec& gaitNamed(const gait::GaitTable& table, const std::string& name) {
  const gait::GaitSpec* g = table.find(name);
  if (g == nullptr) throw std::runtime_error("no gait '" + name + "'");
  return *g;
}
inline const gait::GaitSpec& gaitNamed(const std::string& name) { return gaitNamed(gaitTable(), name); }

inline const config::ControllerConfig& controllerConfig() {
  static const config::ControllerConfig c = config::loadController(sourcePath("config/controller.yaml"));
  return c;
}

}  // namespace leggo::test
