#include "suite_fault_phases.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <string>
#include <vector>

#include "default_paths.hpp"
#include "shell_quote.hpp"

namespace leggo::app {
namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ",") + w;
  return s;
}

// The script's `--check`: its exit status and what it printed.
int checkedBy(const PooledRun& run, std::string& said) {
  std::string cmd = shellQuoted(run.program);
  for (const std::string& a : run.args) cmd += " " + shellQuoted(a);
  FILE* pipe = ::popen((cmd + " --check 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) said += buf;
  const int status = ::pclose(pipe);
  while (!said.empty() && said.back() == '\n') said.pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

fs::path faultPhasesFolder(const fs::path& suite_out) { return suite_out / "fault_phases"; }

std::optional<PooledRun> planFaultPhases(config::Section& root, const fs::path& suite_out, int jobs, bool full) {
  if (!root.has("fault_phases")) return std::nullopt;
  config::Section item = root.section("fault_phases", "leg failures struck at every phase of the gait");
  const std::vector<std::string> legs = item.texts("legs", "the legs the faults strike (FL, ML, RL, FR, MR, RR)");
  const std::vector<std::string> types =
      item.has("types") ? item.texts("types", "the fault types (default: every one tools/fault_matrix.py has)")
                        : std::vector<std::string>{};
  const long long phases = item.integer("phases", 1, 100, "", "fault times spread over one gait cycle");
  const long long seeds = item.integer("seeds", 1, 100, "", "seeds, first_seed..first_seed+N-1");
  const long long first = item.integer("first_seed", 1, 1000000, "", "the first seed");
  item.finish();
  PooledRun run;
  run.label = full ? "fault phases, the full sweep (tools/fault_phases.py)" : "fault phases (tools/fault_phases.py)";
  run.program = "/usr/bin/python3";
  run.args = {defaultConfigPath("tools/fault_phases.py"), "--out", faultPhasesFolder(suite_out).string(),
              "--phases", std::to_string(phases),
              "--seeds", std::to_string(first) + "-" + std::to_string(first + seeds - 1),
              "--jobs", std::to_string(jobs), "--leggo", fs::read_symlink("/proc/self/exe").string()};
  // The full sweep leaves legs and types to the script's defaults: all of them.
  if (!full) run.args.insert(run.args.end(), {"--legs", joined(legs)});
  if (!types.empty() && !full) run.args.insert(run.args.end(), {"--types", joined(types)});
  std::string said;
  const int status = checkedBy(run, said);
  if (status != 0)
    root.fail("fault_phases", said.empty() ? "tools/fault_phases.py could not be run (" + run.program + ")" : said);
  if (!said.empty()) run.label += ": " + said;  // the script's plan, e.g. "144 runs: 6 cases x 8 phases x 3 seeds"
  return run;
}

}  // namespace leggo::app
