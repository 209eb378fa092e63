#include "leggo/experiment/stumble_score.hpp"

#include "leggo/gait/gait_spec.hpp"

namespace leggo::experiment {

void StumbleScorer::close(Swing& s, StumbleScore& score) const {
  if (!s.open) return;
  ++score.swings;
  if (s.face_time >= min_block_) {
    ++score.blocked;
    if (s.fired) ++score.found;
  } else if (s.face_time > 0.0) {
    ++score.grazes;
    if (s.fired) ++score.grazes_fired;
  } else {
    if (s.fired) ++score.false_alarms;
    if (s.face_late) ++score.faces_on_descent;
  }
  s = Swing{};
}

void StumbleScorer::add(const RunRow& row) {
  const double dt = started_ ? row.t - last_t_ : 0.0;
  started_ = true;
  last_t_ = row.t;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    Swing& s = legs_[i];
    const auto signal = static_cast<gait::Signal>(row.signal[i]);
    if (signal == gait::Signal::Stance) {
      close(s, score_);
      continue;
    }
    s.open = true;
    const bool rising = signal == gait::Signal::Liftoff || signal == gait::Signal::Midswing;
    if (row.face_contact[i] && rising) s.face_time += dt;
    if (row.face_contact[i] && !rising) s.face_late = true;
    if (row.stumble[i]) s.fired = true;
  }
}

StumbleScore StumbleScorer::finish() const {
  StumbleScore score = score_;
  for (Swing s : legs_) close(s, score);
  return score;
}

}  // namespace leggo::experiment
