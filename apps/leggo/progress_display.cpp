#include "progress_display.hpp"

#include <unistd.h>

#include <cmath>

#include "leggo/experiment/progress_estimate.hpp"

namespace leggo::app {
namespace {

using experiment::clockText;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "elapsed 0:45  ETA 0:45": the clock of work `share` done.
std::string clockFigures(double share, double elapsed) {
  return "elapsed " + clockText(elapsed) + "  ETA " + clockText(experiment::etaSeconds(share, elapsed));
}

// "##########----------" for a share 0..1.
std::string bar(double fraction, int width) {
  const int filled = static_cast<int>(std::floor(width * std::clamp(fraction, 0.0, 1.0)));
  return std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(width - filled), '-');
}

}  // namespace

ProgressOutput progressOutput(bool quiet, std::FILE* stream) {
  if (quiet) return ProgressOutput::Quiet;
  return isatty(fileno(stream)) != 0 ? ProgressOutput::Terminal : ProgressOutput::Lines;
}

BatchProgress::BatchProgress(std::size_t total, ProgressOutput output)
    : total_(total), output_(output), start_(std::chrono::steady_clock::now()) {
  refresh();
}

BatchProgress::~BatchProgress() {
  if (status_shown_) {
    std::fputc('\n', stdout);  // the last status line stays, as the batch's total
    std::fflush(stdout);
  }
}

double BatchProgress::share() const {
  return total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
}

std::string BatchProgress::figures() const {
  const double elapsed = secondsSince(start_);
  char rate[32];
  std::snprintf(rate, sizeof rate, "  %.1f runs/min", experiment::perMinute(static_cast<double>(done_), elapsed));
  return clockFigures(share(), elapsed) + rate;
}

void BatchProgress::clearStatus() {
  if (status_shown_) std::fputs("\r\033[K", stdout);
  status_shown_ = false;
}

void BatchProgress::ended(const std::string& label, std::string_view outcome) {
  ++done_;
  if (output_ == ProgressOutput::Quiet && outcome != "FAILED") return;
  clearStatus();
  std::printf("  [%zu/%zu] %-40s %.*s", done_, total_, label.c_str(), static_cast<int>(outcome.size()), outcome.data());
  if (output_ == ProgressOutput::Lines) std::printf("   (%s)", figures().c_str());
  std::fputc('\n', stdout);
  refresh();
  std::fflush(stdout);
}

void BatchProgress::say(const std::string& line) {
  clearStatus();
  std::fflush(stdout);
  std::fprintf(stderr, "%s\n", line.c_str());
  refresh();
}

void BatchProgress::refresh() {
  if (output_ != ProgressOutput::Terminal) return;
  std::printf("\r\033[K  [%zu/%zu] %s %3.0f %%  %s", done_, total_, bar(share(), 20).c_str(), 100.0 * share(),
              figures().c_str());
  std::fflush(stdout);
  status_shown_ = true;
}

RunProgressBar::RunProgressBar(double duration_s, double distance_m, ProgressOutput output)
    : duration_(duration_s), distance_(distance_m), output_(output), start_(std::chrono::steady_clock::now()) {}

void RunProgressBar::update(double t, double progress_m, double real_time_factor) {
  if (output_ == ProgressOutput::Quiet) return;
  const double share = experiment::runFraction(t, duration_, progress_m, distance_);
  const double elapsed = secondsSince(start_);
  char along[64] = "";
  if (distance_ > 0.0) std::snprintf(along, sizeof along, "  %6.2f / %.1f m", progress_m, distance_);
  char text[256];
  std::snprintf(text, sizeof text, "t %6.1f / %.0f s%s  %5.1fx real time  %s", t, duration_, along, real_time_factor,
                clockFigures(share, elapsed).c_str());
  if (output_ == ProgressOutput::Terminal) {
    std::fprintf(stderr, "\r\033[K[%s] %3.0f %%  %s", bar(share, 30).c_str(), 100.0 * share, text);
    bar_shown_ = true;
  } else {
    // A line at each tenth: a run's log file stays short.
    const int tenth = static_cast<int>(std::floor(10.0 * share));
    if (tenth <= last_tenth_) return;
    last_tenth_ = tenth;
    std::fprintf(stderr, "leggo run: %3.0f %%  %s\n", 100.0 * share, text);
  }
  std::fflush(stderr);
}

void RunProgressBar::say(const std::string& line) {
  std::fprintf(stderr, "%s%s\n", bar_shown_ ? "\r\033[K" : "", line.c_str());
  bar_shown_ = false;
}

void RunProgressBar::finish() {
  if (bar_shown_) std::fputc('\n', stderr);
  bar_shown_ = false;
}

}  // namespace leggo::app
