#include "run_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include "exit_codes.hpp"

extern char** environ;

namespace leggo::app {
namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void onPoolSignal(int signo) { g_stop_signal.store(signo); }
extern "C" void onChildEnded(int) {}  // only to wake sigsuspend (SIGCHLD, and SIGALRM: the clock)

// While the pool runs: the stop signals set g_stop_signal, SIGCHLD wakes it.
// All of them stay blocked except inside sigsuspend, so none can arrive
// between a look at the flag and the wait (a SIGTERM there waited for the
// next child to end before it was passed on).
class PoolSignals {
 public:
  PoolSignals() {
    g_stop_signal.store(0);
    sigset_t ours;
    sigemptyset(&ours);
    for (int signo : stopSignals()) sigaddset(&ours, signo);
    sigaddset(&ours, SIGCHLD);
    sigaddset(&ours, SIGALRM);
    sigprocmask(SIG_BLOCK, &ours, &before_);
    struct sigaction sa {};
    sigemptyset(&sa.sa_mask);
    for (int signo : stopSignals()) install(signo, onPoolSignal, sa);
    install(SIGCHLD, onChildEnded, sa);
    install(SIGALRM, onChildEnded, sa);
    waiting_ = before_;
    for (int signo : stopSignals()) sigdelset(&waiting_, signo);
    sigdelset(&waiting_, SIGCHLD);
    sigdelset(&waiting_, SIGALRM);
    // A child starts with the stop signals blocked: one passed on before it
    // has its handlers stays pending until `leggo run` installs them and
    // unblocks (it would otherwise die of it, leaving no word and no folder).
    child_ = before_;
    for (int signo : stopSignals()) sigaddset(&child_, signo);
    sigdelset(&child_, SIGCHLD);
    sigdelset(&child_, SIGALRM);
  }
  ~PoolSignals() {
    stopClock();
    for (const auto& [signo, old] : saved_) sigaction(signo, &old, nullptr);
    sigprocmask(SIG_SETMASK, &before_, nullptr);
  }
  PoolSignals(const PoolSignals&) = delete;
  PoolSignals& operator=(const PoolSignals&) = delete;

  /// Until a stop signal, a child's end or the clock (returns at once if one is pending).
  void wait() const { sigsuspend(&waiting_); }
  /// A SIGALRM every second, to wake wait() for the status line's clock.
  void startClock() {
    const itimerval every_second{{1, 0}, {1, 0}};
    clock_ = setitimer(ITIMER_REAL, &every_second, nullptr) == 0;
  }
  void stopClock() {
    if (!clock_) return;
    const itimerval off{};
    setitimer(ITIMER_REAL, &off, nullptr);
    clock_ = false;
  }
  /// The mask a child starts with: the parent's from before, the stop signals blocked.
  const sigset_t& childMask() const { return child_; }

 private:
  void install(int signo, void (*handler)(int), struct sigaction sa) {
    sa.sa_handler = handler;
    struct sigaction old {};
    sigaction(signo, &sa, &old);
    saved_.emplace_back(signo, old);
  }
  sigset_t before_{}, waiting_{}, child_{};
  bool clock_ = false;
  std::vector<std::pair<int, struct sigaction>> saved_;
};

int spawnRun(const std::string& leggo, const PooledRun& run, const sigset_t& mask, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!run.output.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, run.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  // The child starts with the default dispositions, whatever the pool's
  // handlers, and childMask(): it installs its own handlers and unblocks.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int signo : stopSignals()) sigaddset(&defaults, signo);
  sigaddset(&defaults, SIGCHLD);
  sigaddset(&defaults, SIGALRM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &mask);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<std::string> args = {run.program.empty() ? leggo : run.program};
  args.insert(args.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid, args[0].c_str(), &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}

}  // namespace

const std::vector<int>& stopSignals() {
  static const std::vector<int> signals = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2};
  return signals;
}

int defaultJobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

PoolResult runPool(const std::vector<PooledRun>& runs, int jobs, ProgressOutput output) {
  const std::string leggo = std::filesystem::read_symlink("/proc/self/exe").string();
  PoolSignals signals;
  BatchProgress progress(runs.size(), output);
  if (progress.terminal()) signals.startClock();
  std::map<pid_t, std::size_t> running;
  PoolResult result;
  result.status.assign(runs.size(), kNotStarted);
  std::size_t next = 0;
  int forwarded = 0;  // the signal last passed on to the children
  auto report = [&](std::size_t i) {
    const int s = result.status[i];
    const char* what = result.signal != 0 && !ranToItsEnd(s) ? "interrupted"
                       : s == 0                                 ? "ok"
                       : s == kExitFell                         ? "fell"
                       : s == kExitStalled                      ? "stalled"
                       : s == kExitShortOfGoal                  ? "short of the goal"
                                                                : "FAILED";
    progress.ended(runs[i].label, what);
  };
  for (;;) {
    const int signo = g_stop_signal.load();
    if (signo != 0 && signo != forwarded) {
      if (result.signal == 0) {
        progress.say("leggo: " + std::string(strsignal(signo)) + ": starting no further run; stopping the " +
                     std::to_string(running.size()) + " running (each keeps its folder, marked complete: false)");
      }
      result.signal = signo;
      forwarded = signo;
      for (const auto& [pid, i] : running) ::kill(pid, signo);
    }
    while (result.signal == 0 && next < runs.size() && static_cast<int>(running.size()) < jobs) {
      pid_t pid = 0;
      if (spawnRun(leggo, runs[next], signals.childMask(), pid) != 0) {
        progress.say("leggo: cannot start " + runs[next].label);
        result.status[next] = 1;
        report(next);
      } else {
        running[pid] = next;
      }
      ++next;
    }
    bool reaped = false;
    for (;;) {
      int ws = 0;
      const pid_t pid = ::waitpid(-1, &ws, WNOHANG);
      if (pid <= 0) break;
      const auto it = running.find(pid);
      if (it == running.end()) continue;  // not one of ours
      const std::size_t i = it->second;
      running.erase(it);
      result.status[i] = WIFEXITED(ws) ? WEXITSTATUS(ws) : WIFSIGNALED(ws) ? exitForSignal(WTERMSIG(ws)) : 1;
      report(i);
      reaped = true;
    }
    if (running.empty() && (next == runs.size() || result.signal != 0)) break;
    if (!reaped) {
      signals.wait();
      progress.refresh();
    }
  }
  signals.stopClock();
  if (result.signal != 0 && next < runs.size())
    progress.say("  " + std::to_string(runs.size() - next) + " of " + std::to_string(runs.size()) + " runs not started");
  return result;
}

}  // namespace leggo::app
