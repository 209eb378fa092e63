// `leggo campaign FILE [--out DIR] [--jobs N] [--slurm [--wait] [--partition P]] [--summarize | --resume]`:
// a robustness campaign (campaign_plan.hpp) run as `leggo run` processes,
// locally (default) or as a Slurm job array, then summarised by
// tools/report/campaign.py (success rates with confidence intervals, heat
// maps, box plots, the failures with the command that re-runs each).
#include <sys/wait.h>

#include <cctype>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "campaign_plan.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "log_kinds.hpp"
#include "output_errors.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/io/output_file.hpp"
#include "run_pool.hpp"
#include "shell_quote.hpp"

namespace leggo::app {
namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  std::string file;
  std::string out;
  int jobs = 0;
  bool slurm = false;
  bool wait = false;
  std::string partition;
  bool summarize = false;
  bool resume = false;
  bool quiet = false;
  std::string log = "csv";  // each run's, log_kinds.hpp
};

int summarize(const fs::path& out) {
  const std::string cmd = "/usr/bin/python3 " + shellQuoted(defaultConfigPath("tools/report/campaign.py")) + " " +
                          shellQuoted(out.string());
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == kExitBadInput) return kExitBadInput;
    if (WIFEXITED(status) && WEXITSTATUS(status) == kExitIncomplete) return kExitIncomplete;  // said by the tool
    std::cerr << "leggo campaign: the summary tool failed (" << cmd << ")\n";
    return 1;
  }
  return kExitOk;
}

// A command's standard output (sbatch --parsable prints the job id).
bool capture(const std::string& cmd, std::string& output) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return false;
  char buf[256];
  output.clear();
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return status == 0;
}

// The job array: task k runs line k+1 of tasks.txt; then a summary job that
// waits for the whole array (afterany: a failed or fallen run is still a
// result). No scheduler of our own: Slurm runs them where and when it can.
int submitToSlurm(const CampaignOptions& o, const CampaignPlan& plan, const std::vector<CampaignRun>& todo,
                  const fs::path& out) {
  const fs::path slurm = fs::absolute(out / "slurm");
  fs::create_directories(slurm);
  std::string tasks;
  for (const CampaignRun& r : todo) tasks += r.scenario.string() + "\t" + r.folder.string() + "\n";
  io::writeFileAtomically(slurm / "tasks.txt", tasks, "Slurm task list");
  const std::string leggo = fs::read_symlink("/proc/self/exe").string();
  const std::string partition = o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n";
  const std::string array =
      "#!/bin/bash\n"
      "# One `leggo run` of campaign " + plan.name + " per array task (written by leggo campaign --slurm).\n"
      "#SBATCH --job-name=leggo-" + plan.name + "\n" + partition +
      "#SBATCH --array=0-" + std::to_string(todo.size() - 1) + "\n"
      "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output=" + (slurm / "task_%a.txt").string() + "\n"
      "set -euo pipefail\n"
      "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shellQuoted((slurm / "tasks.txt").string()) + ")\n"
      "scenario=${line%%$'\\t'*}\nfolder=${line#*$'\\t'}\n"
      "mkdir -p \"$(dirname \"$folder\")\"\n"
      "exec " + shellQuoted(leggo) + " run \"$scenario\" --out \"$folder\" --quiet --log " + shellQuoted(o.log) + "\n";
  io::writeFileAtomically(slurm / "array.sh", array, "Slurm array script");
  const std::string summary =
      "#!/bin/bash\n"
      "# The campaign's summary, once every task of the array has ended (written by leggo campaign --slurm).\n"
      "#SBATCH --job-name=leggo-" + plan.name + "-summary\n" + partition +
      "#SBATCH --ntasks=1\n"
      "#SBATCH --output=" + (slurm / "summary.txt").string() + "\n"
      "exec " + shellQuoted(leggo) + " campaign " + shellQuoted(fs::absolute(o.file).string()) + " --out " +
      shellQuoted(fs::absolute(out).string()) + " --summarize\n";
  io::writeFileAtomically(slurm / "summary.sh", summary, "Slurm summary script");

  std::string array_id, summary_id;
  if (!capture("sbatch --parsable " + shellQuoted((slurm / "array.sh").string()), array_id) || array_id.empty()) {
    std::cerr << "leggo campaign: sbatch refused the job array (" << (slurm / "array.sh").string()
              << "); is a Slurm controller reachable (sinfo)?\n";
    return 1;
  }
  array_id = array_id.substr(0, array_id.find(';'));  // "ID;CLUSTER" on a federation
  if (!capture("sbatch --parsable --dependency=afterany:" + array_id + " " + shellQuoted((slurm / "summary.sh").string()),
               summary_id) || summary_id.empty()) {
    std::cerr << "leggo campaign: sbatch refused the summary job; the array " << array_id
              << " runs; summarise it later with: leggo campaign " << o.file << " --out " << out.string()
              << " --summarize\n";
    return 1;
  }
  summary_id = summary_id.substr(0, summary_id.find(';'));
  std::printf("campaign %s: %zu runs submitted to Slurm as array job %s; summary job %s after it -> %s\n",
              plan.name.c_str(), todo.size(), array_id.c_str(), summary_id.c_str(),
              (out / "summary.json").string().c_str());
  std::fflush(stdout);
  if (!o.wait) return kExitOk;
  // Poll the queue rather than `sbatch --wait`, which backs off for up to 32 s.
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    std::string queued;
    if (!capture("squeue -h -o %i -j " + array_id + "," + summary_id + " 2>/dev/null", queued)) queued.clear();
    if (queued.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  if (!fs::exists(out / "summary.json", ec)) {
    std::cerr << "leggo campaign: the Slurm jobs ended without a summary; see " << (slurm / "summary.txt").string() << "\n";
    return 1;
  }
  std::printf("campaign %s: Slurm jobs done in %.1f s; summary %s\n", plan.name.c_str(), wall,
              (out / "campaign.html").string().c_str());
  return kExitOk;
}

int runCampaign(CampaignOptions o) {
  o.file = inputFile(o.file);  // as given, else from leggo's data folder
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out.empty() ? fs::path("runs") / ("campaign_" + fs::path(o.file).stem().string()) : fs::path(o.out);
  if (o.summarize) {
    std::error_code ec;
    if (!fs::exists(out / "plan.json", ec)) {
      std::cerr << "leggo campaign: " << out.string() << " holds no planned campaign (no plan.json)\n";
      return kExitBadInput;
    }
    return summarize(out);
  }
  const std::string folder_text = fs::absolute(out).string();
  if (folder_text.find_first_of("\t\n") != std::string::npos) {
    std::cerr << "leggo campaign: --out " << out.string() << " has a tab or a newline in its path\n";
    return kExitBadInput;
  }
  CampaignPlan plan;
  try {
    if (o.resume) {
      std::error_code ec;
      if (!fs::exists(out / "plan.json", ec)) {
        std::cerr << "leggo campaign: --resume: " << out.string() << " holds no planned campaign (no plan.json); "
                  << "start it without --resume\n";
        return kExitBadInput;
      }
    } else {
      io::claimOutputFolder(out, "--out");
    }
    plan = planCampaign(o.file, out, o.resume);
  } catch (const std::exception& e) {  // bad input, or a folder that cannot be written (io::OutputError, fs)
    return exitFor("campaign", e);
  }
  // Resuming: only the runs without a finished result (not run, interrupted, failed).
  std::vector<CampaignRun> todo;
  for (const CampaignRun& r : plan.runs)
    if (!o.resume || !runFinished(r)) todo.push_back(r);
  if (o.resume) {
    std::printf("campaign %s: resuming %s: %zu of %zu runs finished, %zu to run\n", plan.name.c_str(),
                out.string().c_str(), plan.runs.size() - todo.size(), plan.runs.size(), todo.size());
    std::fflush(stdout);
    if (todo.empty()) return summarize(out);
  }
  if (o.slurm) return submitToSlurm(o, plan, todo, out);

  const int jobs = o.jobs > 0 ? o.jobs : defaultJobs();
  std::printf("campaign %s: %zu cells x %d seeds = %zu runs, %d at a time -> %s\n", plan.name.c_str(),
              plan.cells.size(), plan.seeds, todo.size(), jobs, out.string().c_str());
  std::fflush(stdout);
  std::vector<PooledRun> pooled;
  for (const CampaignRun& r : todo) {
    fs::create_directories(r.folder.parent_path());
    pooled.push_back({r.cell + " seed " + std::to_string(r.seed),
                      {"run", r.scenario.string(), "--out", r.folder.string(), "--quiet", "--log", o.log}, r.folder.string() + ".txt"});
  }
  // A fall or a failure is a result: the summary counts it. A stop signal
  // leaves the campaign incomplete: summarised as such, and its exit.
  const PoolResult pool = runPool(pooled, jobs, progressOutput(o.quiet, stdout));
  const int status = summarize(out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("campaign %s: %.1f s wall time; summary: %s\n", plan.name.c_str(), wall, (out / "campaign.html").string().c_str());
  if (pool.signal != 0) {
    std::fprintf(stderr, "leggo campaign: interrupted by %s; the campaign is incomplete (its summary says which runs "
                 "did not finish)\n", strsignal(pool.signal));
    return exitForSignal(pool.signal);
  }
  return status;
}

}  // namespace

Runner addCampaignCommand(CLI::App& app) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* cmd = app.add_subcommand("campaign", "a robustness campaign: scenarios x parameters x seeds, summarised");
  cmd->add_option("file", o->file, "campaign file (scenarios/campaigns/*.yaml)")->required();
  cmd->add_option("--out", o->out, "campaign folder (default runs/campaign_<file name>)");
  cmd->add_option("--jobs", o->jobs, "local runs at a time (default: all cores)")->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", o->quiet, "no progress display: only failures, and the summary at the end");
  addLogOption(cmd, o->log);  // handed to each run (none: metrics only, for a campaign of long runs)
  cmd->add_flag("--slurm", o->slurm, "submit the runs as a Slurm job array (sbatch) and the summary as a job after it");
  cmd->add_flag("--wait", o->wait, "with --slurm: wait for the jobs and the summary");
  cmd->add_option("--partition", o->partition, "with --slurm: the Slurm partition");
  cmd->add_flag("--summarize", o->summarize, "only summarise the runs already in --out (exit 5 while some have not finished)");
  cmd->add_flag("--resume", o->resume, "run only what --out's unchanged plan has not finished (not run, interrupted, "
                                       "failed), then summarise");
  return [o]() {
    for (const char c : o->partition) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != ',') {
        std::cerr << "leggo campaign: --partition '" << o->partition << "' is not a partition name\n";
        return kExitBadInput;
      }
    }
    if (o->resume && o->summarize) {
      std::cerr << "leggo campaign: --resume runs what is missing and summarises; --summarize only summarises: give one\n";
      return kExitBadInput;
    }
    if (o->wait && !o->slurm) {
      std::cerr << "leggo campaign: --wait goes with --slurm (a local campaign always waits)\n";
      return kExitBadInput;
    }
    return runCampaign(*o);
  };
}

}  // namespace leggo::app
