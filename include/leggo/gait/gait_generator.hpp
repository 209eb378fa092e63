#pragma once
// The Gait Generator: a clock that turns a step frequency and a gait into,
// per leg and per tick, the active signal (stance, liftoff, midswing,
// touchdown) and the progress through it.
//
// Timing. A global phase Φ advances at the step frequency f. Leg i's phase
// is ψ_i = Φ − φ_i (φ_i its offset); within a cycle, u_i = frac(ψ_i). A leg
// stands while u < β (duty factor) and swings for u ∈ [β, 1); swing progress
// s = (u − β)/(1 − β) runs 0 → 1 and is split into liftoff, midswing and
// touchdown.
//
// Changing frequency: f moves towards the new value at a bounded rate, so
// phases stay continuous and their rates change smoothly.
// Changing gait: offsets, duty factor and split blend linearly from the old
// gait to the new one over `transition_cycles` step cycles, each offset the
// shorter way round the cycle. The blend rate is held below half the step
// frequency, so every leg's phase keeps moving forward. A leg that has lifted
// off keeps the duty factor and split it lifted off with until it lands, so
// a swing never turns into stance in mid-air and its progress never runs
// backwards. The trajectory engine replans a swing whenever its progress rate
// changes, so neither change makes a jump in any tip trajectory.
//
// Events carry the fraction of the tick elapsed before they happened, so the
// trajectory engine can switch between stance and swing at the exact instant.
// Nothing here allocates; advance() is called once per control tick.

#include <array>

#include "leggo/gait/gait_spec.hpp"

namespace leggo::gait {

struct LegTiming {
  Signal signal = Signal::Stance;
  double progress = 0.0;        ///< through the active signal, [0, 1]
  double swing_progress = 0.0;  ///< through the whole swing, [0, 1]; 0 in stance
  double swing_rate = 0.0;      ///< d(swing_progress)/dt, 1/s (also defined in stance)
  double stance_duration = 0.0; ///< s, duration of a stance at the current timing
  SwingSplit split; ///< the split this swing uses
  bool lifted_off = false;      ///< liftoff happened during the last tick
  bool touched_down = false;    ///< touchdown happened during the last tick
  double event_fraction = 0.0;  ///< share of the last tick before the event
};

class GaitGenerator {
 public:
  /// Start the clock with all legs standing on their nominal footholds. The
  /// global phase is chosen to leave the least stance still to walk from
  /// there, with every leg caught in its swing window at most half-way in;
  /// those swing at once from the ground (a shortened first step). `gait`
  /// must outlive the generator (it is the gait table's entry).
  void start(const GaitSpec& gait, double frequency);

  /// Target step frequency (Hz); reached at `frequency_rate` Hz/s.
  void setFrequency(double frequency, double frequency_rate);
  /// Blend to another gait over `transition_cycles` step cycles (at least 1).
  void setGait(const GaitSpec& gait, double transition_cycles);

  /// Keep leg i on the ground at its next liftoff (it will try again a cycle later).
  void setHold(int leg, bool hold) { legs_[static_cast<std::size_t>(leg)].hold = hold; }

  void advance(double dt);

  const LegTiming& leg(int i) const { return timing_[static_cast<std::size_t>(i)]; }
  double frequency() const { return frequency_; }
  double targetFrequency() const { return target_frequency_; }
  double dutyFactor() const;            ///< current (blended) duty factor
  bool transitioning() const { return blend_ < 1.0; }
  double phase() const { return phase_; }  ///< global phase Φ, unwrapped (cycles)


 private:
  struct LegClock {
    double psi = 0.0;     // unwrapped leg phase (cycles)
    bool swinging = false;
    double swing_duty = 0.5;  // duty factor latched at liftoff
    SwingSplit split;
    double swing_end = 0.0;   // psi at which this swing lands
    bool hold = false;
    bool pending_liftoff = false;  // caught in the swing window by start()
  };

  double offsetOf(int leg) const;
  SwingSplit currentSplit() const;
  void describe(int leg, double phase_rate);

  double phase_ = 0.0;
  double frequency_ = 1.0;
  double target_frequency_ = 1.0;
  double frequency_rate_ = 1.0;
  // A blend runs from the timing in force when it began (base_*) to `to_`.
  const GaitSpec* to_ = nullptr;
  std::array<double, model::kNumLegs> base_offset_{};
  std::array<double, model::kNumLegs> offset_delta_{};  // the shorter way round, |δ| ≤ 1/2
  double base_duty_ = 0.5;
  SwingSplit base_split_{};
  double blend_ = 1.0;  // 0 → base, 1 → to_
  double transition_cycles_ = 1.0;
  std::array<LegClock, model::kNumLegs> legs_{};
  std::array<LegTiming, model::kNumLegs> timing_{};
};

}  // namespace leggo::gait
