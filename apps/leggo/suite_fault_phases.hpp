#pragma once
// A suite's `fault_phases:` item: the leg-failure cases struck at every
// phase of the gait (tools/fault_phases.py), run after the suite's own runs
// and tabulated in its report.

#include <filesystem>
#include <optional>

#include "leggo/config/yaml_section.hpp"
#include "run_pool.hpp"

namespace leggo::app {

/// The folder under the suite's that the item's runs and table go to.
std::filesystem::path faultPhasesFolder(const std::filesystem::path& suite_out);

/// The script's command from the manifest's `fault_phases` section (legs,
/// types, phases, seeds, first_seed), checked by the script itself before
/// any run starts: what it refuses is a ConfigError at the section. None
/// when the manifest has no such item. `full`: every fault type on every
/// leg instead of the manifest's legs and types (its phases and seeds kept).
std::optional<PooledRun> planFaultPhases(config::Section& root, const std::filesystem::path& suite_out, int jobs,
                                         bool full);

}  // namespace leggo::app
