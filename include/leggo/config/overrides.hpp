#pragma once
// Values set on top of a configuration file's: a scenario's
// `controller_overrides` and `plant_overrides`, or a campaign grid's
// `controller.KEY` and `plant.KEY` parameters. A study of one gain or one
// plant parameter then needs no copy of the file it changes.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace leggo::config {

/// One value set over a file's.
struct Override {
  std::string key;     ///< dotted, as in the file it overrides: "locomotion.swing_height"
  std::string value;   ///< YAML flow text that reads back as written: 0.15, tripod, [0, 0, 1], '800'
  std::string file;    ///< where it was set: a scenario or a campaign file
  int line = 0;        ///< its line there (1-based; 0: none)
  std::string origin;  ///< the key it was set at there: "controller_overrides.locomotion.swing_height"
};
using Overrides = std::vector<Override>;

/// Writes a scalar or a (nested) list of scalars so that it reads back the
/// same: quoted text stays quoted (a quoted "800" is text, not a number).
void emitValue(YAML::Emitter& out, const YAML::Node& node);
/// emitValue's text.
std::string flowText(const YAML::Node& node);

/// Sets each override's value in `root` (a parsed file's top mapping,
/// `path` its name). Every section on the way to the key must be in the
/// file; the key itself may be new (an optional key). A ConfigError at the
/// override's file, line and key otherwise.
void applyOverrides(YAML::Node& root, const std::string& path, const Overrides& overrides);

class ConfigError;
/// An error a loader found at an overridden key is the override's: rethrown
/// at its file, line and key, saying which file it overrides. Returns when
/// the error is at no overridden key.
void rethrowAtOverride(const ConfigError& error, const std::string& path, const Overrides& overrides);

}  // namespace leggo::config
