#pragma once
// What a progress display says about work under way: how far along it is
// against the end condition it will really stop at, and when it will end.
// Pure arithmetic, shared by `leggo run` (one run: simulated time and path)
// and `leggo suite` / `leggo campaign` (a batch of runs).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace leggo::experiment {

/// How far a run is towards its end, 0 to 1: it ends at its duration or,
/// with a distance (> 0), when its progress along the commanded path
/// reaches that distance, whichever comes first, so the larger share counts.
inline double runFraction(double t, double duration, double progress_m, double distance_m) {
  double f = duration > 0.0 ? t / duration : 0.0;
  if (distance_m > 0.0) f = std::max(f, progress_m / distance_m);
  return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0;
}

/// Seconds left if the rest goes at the pace so far: elapsed · (1 − f) / f.
/// NaN while nothing is done yet (no pace to go by).
inline double etaSeconds(double fraction, double elapsed_s) {
  if (!(fraction > 0.0) || !(elapsed_s >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return elapsed_s * (1.0 - std::min(fraction, 1.0)) / fraction;
}

/// Runs finished per minute of wall time; 0 before the first second.
inline double perMinute(double done, double elapsed_s) { return elapsed_s >= 1.0 ? 60.0 * done / elapsed_s : 0.0; }

/// A duration as a clock: "0:07", "12:05", "1:02:03"; "--:--" when not known.
inline std::string clockText(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 360000.0) return "--:--";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace leggo::experiment
