#pragma once
// How well the contact detector (controller side, from the SEA torques) tells
// each foot's contact, scored against MuJoCo's contacts (ground truth, never
// given to the controller): precision, recall and F1 of "in contact" tick by
// tick, and the delay from each true touchdown and liftoff to the
// detector's, median and p95.
//
// A foot is truly in contact while MuJoCo's normal force on it exceeds
// `truth_force` (a foot that merely touches, carrying next to nothing — on
// grass, unloading at the end of stance — is not yet or no longer standing on
// it). The truth is then debounced: an episode of contact or of flight shorter
// than `min_episode` (a foot tapping the ground and bouncing off, a stance
// foot chattering) is merged into its surroundings and counted as an
// impact, not scored. A detector transition up to `early` before a true
// event counts, with a negative delay; a true touchdown with no detector
// touchdown before the foot's next true liftoff is missed (likewise liftoff).
// An episode the run's end cuts shorter than `min_episode` is not scored.
// Not real-time code: the run's states are kept and scored at the end.

#include <array>
#include <vector>

#include "leggo/model/robot_model.hpp"
#include "leggo/experiment/run_log.hpp"

namespace leggo::experiment {

struct ContactScore {
  long true_positive = 0, false_positive = 0, false_negative = 0;  ///< ticks
  double precision = 0.0, recall = 0.0, f1 = 0.0;
  int touchdowns = 0, missed_touchdowns = 0, liftoffs = 0, missed_liftoffs = 0;
  int impacts = 0;  ///< true episodes shorter than min_episode (not scored)
  double touchdown_delay_median_ms = 0.0, touchdown_delay_p95_ms = 0.0;
  double liftoff_delay_median_ms = 0.0, liftoff_delay_p95_ms = 0.0;
};

class ContactScorer {
 public:
  explicit ContactScorer(double truth_force = 5.0, double min_episode = 0.010, double early = 0.020)
      : truth_force_(truth_force), min_episode_(min_episode), early_(early) {}
  void add(const RunRow& row);
  ContactScore finish() const;

 private:
  double truth_force_, min_episode_, early_;
  std::vector<double> t_;
  std::array<std::vector<bool>, model::kNumLegs> truth_, est_;
};

}  // namespace leggo::experiment
