#pragma once
// How well the stumble reflex (controller side, from the SEA torques) finds
// blocked swings, scored against MuJoCo (never given to the controller).
// A swing is a leg's run of ticks out of stance (the engine's signal); it was
// truly blocked when, on its way up or across (liftoff or midswing: where
// the reflex acts), MuJoCo had the foot pressed on a face of the ground — a
// contact whose normal is over 45° from the vertical, a riser or a rock's
// side (log column L_face) — for `min_block` in all. A shorter touch is a
// graze: the foot brushed a stair's nose and went on (on the 10 cm stairs,
// development seeds 1-3, grazes of 1-15 ms held the foot back by at most
// 2.9 cm, no more than free swings trail by; blocks of 36 ms and more held
// it by 4.3-5.6 cm). A blocked swing is found when the reflex fired in it; a
// swing the reflex fired in that was neither blocked nor grazed is a false
// alarm. Faces met in the touchdown curve (the foot landing on an edge) are
// counted apart: the reflex does not act there.

#include <array>

#include "leggo/experiment/run_log.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::experiment {

struct StumbleScore {
  int swings = 0;            ///< all legs
  int blocked = 0;           ///< swings MuJoCo had pressed on a face on their way up or across
  int found = 0;             ///< of those, the ones the reflex fired in
  int grazes = 0;            ///< swings with a face contact shorter than min_block on their way up or across
  int grazes_fired = 0;      ///< of those, the ones the reflex fired in
  int false_alarms = 0;      ///< swings it fired in with no face contact before their touchdown curve
  int faces_on_descent = 0;  ///< swings with a face contact only in their touchdown curve
};

class StumbleScorer {
 public:
  explicit StumbleScorer(double min_block = 0.020) : min_block_(min_block) {}
  void add(const RunRow& row);
  StumbleScore finish() const;  ///< a swing the run's end cuts is scored as far as it got

 private:
  struct Swing {
    bool open = false, fired = false, face_late = false;
    double face_time = 0.0;  ///< s pressed on a face on its way up or across
  };
  void close(Swing& s, StumbleScore& score) const;
  std::array<Swing, model::kNumLegs> legs_{};
  StumbleScore score_;
  double min_block_;
  double last_t_ = 0.0;
  bool started_ = false;
};

}  // namespace leggo::experiment
