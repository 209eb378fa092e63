#pragma once
// A scenario: one simulated experiment, described in a YAML file
// (scenarios/*.yaml; README "Scenario files" lists every key).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "leggo/config/controller_loader.hpp"
#include "leggo/config/robot_setup.hpp"
#include "leggo/control/controller_params.hpp"
#include "leggo/experiment/scenario_path.hpp"
#include "leggo/gait/gait_table.hpp"
#include "leggo/sim/fault.hpp"
#include "leggo/sim/simulator.hpp"
#include "leggo/sim/terrain.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::experiment {

/// Seeds are 32-bit, in the scenario file and on the command line alike.
inline constexpr long long kMaxSeed = 4294967295LL;

/// The command from time t on (until the next point): piecewise constant.
struct CommandPoint {
  double t = 0.0;
  trajectory::Twist twist;
};

/// A mass fixed to the body; the controller's stance forces carry it only if known.
struct Payload {
  double mass = 0.0;                                   ///< kg
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, body frame; zero: at the centre of mass
  bool known = true;                                   ///< the controller is told its mass
};

/// An external force on the body's centre of mass, world frame, for a while.
struct Push {
  double t = 0.0;         ///< s, when it starts
  double duration = 0.0;  ///< s
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;         ///< the file it came from
  std::string robot;          ///< resolved paths
  std::string controller;
  /// The controller's mode, overriding the controller file's (the scenario's
  /// optional `mode` key, or `--mode` on the command line); unset: the file's.
  std::optional<control::ControllerMode> mode;
  /// The state estimator's filter, overriding the controller file's (the
  /// scenario's optional `estimator` key, or `--estimator`); unset: the file's.
  std::optional<control::EstimatorFilter> estimator;
  std::string gaits;
  std::string plant;          ///< plant profile (absent in the file: config/plants/realistic.yaml)
  /// Values set over the controller file's and the plant profile's
  /// (`controller_overrides`, `plant_overrides`): one gain or one plant
  /// parameter changed without a copy of the file.
  config::Overrides controller_overrides, plant_overrides;
  sim::TerrainSpec terrain;
  std::string gait = "tripod";
  double step_frequency = 0.0;         ///< Hz (required in the file)
  std::vector<CommandPoint> command;   ///< sorted by t, first at t = 0 (standing, for a path)
  /// Waypoints to walk instead of a command (empty: the command is walked).
  ScenarioPath path;
  double duration = 0.0;               ///< s, the longest the run may take (required in the file)
  double distance = 0.0;               ///< m, stop when this far along the commanded path (0: run for the duration)
  /// s: a run whose progress along the commanded path has not grown for
  /// this long while the command asked it to move has stalled, and ends.
  double stall_after = 10.0;
  std::uint64_t seed = 1;                   ///< the sensor noise's draw, and the others' unless they are named
  std::optional<std::uint64_t> plant_seed;   ///< the plant's model error (absent: `seed`)
  std::optional<std::uint64_t> terrain_seed; ///< the terrain's rocks and undulation (absent: `seed`)
  sim::NoiseSpec noise;
  Payload payload;
  std::vector<Push> pushes;
  sim::Faults faults;                       ///< injected into the plant (fault.hpp)
  double fall_height = 0.2;            ///< m, body above the ground below which the robot has fallen
  double fall_tilt = 0.7;              ///< rad, roll or pitch beyond which it has fallen

  /// The command in force at time t.
  trajectory::Twist commandAt(double t) const;
  /// The sum of the pushes acting at time t, N.
  Eigen::Vector3d pushAt(double t) const;
};

/// Load and validate (ConfigError naming file, line, key). Relative paths in
/// the file are taken from the scenario's folder, then from the working
/// directory, then from the source tree.
Scenario loadScenario(const std::string& path);
/// The same from text (`name` stands for the file in messages; relative
/// paths resolve from the working directory, then the source tree).
Scenario loadScenarioFromString(const std::string& text, const std::string& name);

/// What a scenario names, loaded and checked against it: the robot, the gait
/// table, and the controller's parameters with the scenario's gait, step
/// frequency and payload in them (config/robot_setup.hpp), and the plant.
/// Throws config::ConfigError (an unknown gait, a step frequency outside the
/// controller's range, a payload beyond the robot's, or a bad file).
struct ScenarioSetup : config::RobotSetup {
  sim::SimOptions sim;  ///< control rate, noise, seed and payload for the simulator
};
ScenarioSetup loadScenarioSetup(const Scenario& scenario);

/// The run's three seeds into `o`: each as given (e.g. on the command line),
/// else as the scenario names it, else the (given) seed.
void setSeeds(sim::SimOptions& o, const Scenario& scenario, std::optional<std::uint64_t> seed = {},
              std::optional<std::uint64_t> plant_seed = {}, std::optional<std::uint64_t> terrain_seed = {});

/// The scenario as resolved, as YAML (written beside each run).
std::string scenarioYaml(const Scenario& s);

}  // namespace leggo::experiment
