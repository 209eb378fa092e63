#include "leggo/experiment/contact_score.hpp"

#include "leggo/diagnostics/percentile.hpp"

namespace leggo::experiment {
namespace {

// Episodes shorter than `min_duration` take their neighbours' state (the
// shortest first, so a tap inside a flight merges into the flight); returns
// how many were merged.
int debounce(const std::vector<double>& t, std::vector<bool>& s, double min_duration) {
  struct Episode {
    std::size_t begin, end;  // [begin, end) ticks
  };
  std::vector<Episode> episodes;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k == 0 || s[k] != s[k - 1]) episodes.push_back({k, k + 1});
    else episodes.back().end = k + 1;
  }
  auto duration = [&](const Episode& e) { return t[e.end - 1] - t[e.begin] + (e.end < t.size() ? t[e.end] - t[e.end - 1] : 0.0); };
  int merged = 0;
  for (;;) {
    std::size_t shortest = 0;
    double best = min_duration;
    for (std::size_t e = 1; e + 1 < episodes.size(); ++e) {  // inner episodes only
      if (duration(episodes[e]) < best) {
        best = duration(episodes[e]);
        shortest = e;
      }
    }
    if (shortest == 0) break;
    episodes[shortest - 1].end = episodes[shortest + 1].end;
    episodes.erase(episodes.begin() + static_cast<std::ptrdiff_t>(shortest),
                   episodes.begin() + static_cast<std::ptrdiff_t>(shortest) + 2);
    ++merged;
  }
  bool state = s.empty() ? false : static_cast<bool>(s[0]);
  for (const Episode& e : episodes) {
    for (std::size_t k = e.begin; k < e.end; ++k) s[k] = state;
    state = !state;
  }
  return merged;
}

}  // namespace

void ContactScorer::add(const RunRow& row) {
  t_.push_back(row.t);
  for (std::size_t i = 0; i < truth_.size(); ++i) {
    truth_[i].push_back(row.contact[i] && row.normal_force[i] > truth_force_);
    est_[i].push_back(row.contact_est[i]);
  }
}

ContactScore ContactScorer::finish() const {
  ContactScore s;
  std::vector<double> touchdown_delay, liftoff_delay;
  for (std::size_t i = 0; i < truth_.size(); ++i) {
    std::vector<bool> truth = truth_[i];
    const std::vector<bool>& est = est_[i];
    s.impacts += debounce(t_, truth, min_episode_);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (truth[k] && est[k]) ++s.true_positive;
      if (truth[k] && !est[k]) ++s.false_negative;
      if (!truth[k] && est[k]) ++s.false_positive;
    }
    // Each true event: the detector's matching transition in
    // [event − early, next true event).
    for (std::size_t k = 1; k < truth.size(); ++k) {
      if (truth[k] == truth[k - 1]) continue;
      const bool touchdown = truth[k];
      std::size_t next = k + 1;
      while (next < truth.size() && truth[next] == truth[k]) ++next;
      // An episode the run's end cuts short of min_episode is neither an
      // event nor an impact yet: nothing can tell which it would have been.
      if (next == truth.size() && t_.back() - t_[k] < min_episode_) break;
      (touchdown ? s.touchdowns : s.liftoffs)++;
      // The detector early (it changed at most `early` before, and held), or
      // its first matching transition before the next true event.
      bool found = false;
      if (est[k] == touchdown) {
        std::size_t j = k;
        while (j > 0 && est[j - 1] == touchdown) --j;
        if (j > 0 && t_[k] - t_[j] <= early_) {
          (touchdown ? touchdown_delay : liftoff_delay).push_back(t_[j] - t_[k]);
          found = true;
        }
      }
      for (std::size_t j = k + 1; j < next && !found; ++j) {
        if (est[j] == touchdown && est[j - 1] != touchdown) {
          (touchdown ? touchdown_delay : liftoff_delay).push_back(t_[j] - t_[k]);
          found = true;
        }
      }
      if (!found) (touchdown ? s.missed_touchdowns : s.missed_liftoffs)++;
    }
  }
  const double tp = static_cast<double>(s.true_positive), fp = static_cast<double>(s.false_positive),
               fn = static_cast<double>(s.false_negative);
  s.precision = tp + fp > 0.0 ? tp / (tp + fp) : 0.0;
  s.recall = tp + fn > 0.0 ? tp / (tp + fn) : 0.0;
  s.f1 = s.precision + s.recall > 0.0 ? 2.0 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  s.touchdown_delay_median_ms = 1e3 * diagnostics::percentile(touchdown_delay, 0.5);
  s.touchdown_delay_p95_ms = 1e3 * diagnostics::percentile(touchdown_delay, 0.95);
  s.liftoff_delay_median_ms = 1e3 * diagnostics::percentile(liftoff_delay, 0.5);
  s.liftoff_delay_p95_ms = 1e3 * diagnostics::percentile(liftoff_delay, 0.95);
  return s;
}

}  // namespace leggo::experiment
