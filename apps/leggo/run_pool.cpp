#include "run_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "exit_codes.hpp"

extern char** environ;

namespace leggo::app {
namespace {

int spawnRun(const std::string& leggo, const PooledRun& run, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, run.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> args = {leggo};
  args.insert(args.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid, leggo.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}

}  // namespace

int defaultJobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

std::vector<int> runPool(const std::vector<PooledRun>& runs, int jobs) {
  const std::string leggo = std::filesystem::read_symlink("/proc/self/exe").string();
  std::map<pid_t, std::size_t> running;
  std::vector<int> status(runs.size(), 1);
  std::size_t next = 0, done = 0;
  auto report = [&](std::size_t i) {
    ++done;
    const char* what = status[i] == 0 ? "ok" : status[i] == kExitFell ? "fell" : "FAILED";
    std::printf("  [%zu/%zu] %-40s %s\n", done, runs.size(), runs[i].label.c_str(), what);
    std::fflush(stdout);
  };
  while (done < runs.size()) {
    while (next < runs.size() && static_cast<int>(running.size()) < jobs) {
      pid_t pid = 0;
      if (spawnRun(leggo, runs[next], pid) != 0) {
        std::cerr << "leggo: cannot start " << runs[next].label << "\n";
        status[next] = 1;
        report(next);
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) continue;
    int ws = 0;
    const pid_t pid = wait(&ws);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t i = it->second;
    running.erase(it);
    status[i] = WIFEXITED(ws) ? WEXITSTATUS(ws) : 1;
    report(i);
  }
  return status;
}

}  // namespace leggo::app
