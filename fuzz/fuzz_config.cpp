// libFuzzer target for one of leggo's YAML loaders, chosen at compile time
// (LEGGO_FUZZ_LOADER): any input either loads or raises config::ConfigError;
// every other exception, crash, leak or undefined behaviour is a finding.
// A scenario is loaded with the files it names (loadScenarioSetup), so that
// cross-file checks are fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/experiment/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if LEGGO_FUZZ_LOADER == 1
    (void)leggo::config::loadRobotFromString(text, "fuzz.yaml");
#elif LEGGO_FUZZ_LOADER == 2
    (void)leggo::config::loadGaitsFromString(text, "fuzz.yaml");
#elif LEGGO_FUZZ_LOADER == 3
    (void)leggo::config::loadControllerFromString(text, "fuzz.yaml");
#elif LEGGO_FUZZ_LOADER == 4
    // Then the files it names, together: the checks across files (a payload
    // against the robot's payload_max, the controller against the robot).
    const leggo::experiment::Scenario scenario = leggo::experiment::loadScenarioFromString(text, "fuzz.yaml");
    (void)leggo::experiment::loadScenarioSetup(scenario);
#elif LEGGO_FUZZ_LOADER == 5
    (void)leggo::sim::loadPlantProfileFromString(text, "fuzz.yaml");
#else
#error "LEGGO_FUZZ_LOADER must be 1 (robot), 2 (gaits), 3 (controller), 4 (scenario) or 5 (plant)"
#endif
  } catch (const leggo::config::ConfigError&) {
    // The documented way to reject input.
  }
  return 0;
}
