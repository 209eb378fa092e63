#include "leggo/gait/gait_generator.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::gait {
namespace {

double frac(double x) { return x - std::floor(x); }

double lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace

std::string_view toString(Signal s) {
  switch (s) {
    case Signal::Stance: return "stance";
    case Signal::Liftoff: return "liftoff";
    case Signal::Midswing: return "midswing";
    case Signal::Touchdown: return "touchdown";
  }
  return "unknown";
}

double GaitGenerator::offsetOf(int leg) const {
  const auto i = static_cast<std::size_t>(leg);
  return base_offset_[i] + blend_ * offset_delta_[i];
}

double GaitGenerator::dutyFactor() const { return lerp(base_duty_, to_->duty_factor, blend_); }

SwingSplit GaitGenerator::currentSplit() const {
  return {lerp(base_split_.liftoff, to_->split.liftoff, blend_),
          lerp(base_split_.midswing, to_->split.midswing, blend_),
          lerp(base_split_.touchdown, to_->split.touchdown, blend_)};
}

void GaitGenerator::start(const GaitSpec& gait, double frequency) {
  to_ = &gait;
  base_offset_ = gait.offset;
  offset_delta_.fill(0.0);
  base_duty_ = gait.duty_factor;
  base_split_ = gait.split;
  blend_ = 1.0;
  frequency_ = target_frequency_ = frequency;
  const double beta = gait.duty_factor;

  // The feet all stand on their nominal footholds, which is where a stance
  // leg should be at mid-stance. Pick the start phase that leaves the least
  // stance still to walk (a leg early in stance walks back furthest), among
  // those where every leg caught in its swing window still has at least half
  // its swing to go (a first step from rest needs the time).
  double best_phase = 0.0, best_cost = 1e9;
  constexpr int kCandidates = 720;
  for (int c = 0; c < kCandidates; ++c) {
    const double candidate = static_cast<double>(c) / kCandidates;
    double cost = 0.0;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const double u = frac(candidate - gait.offset[static_cast<std::size_t>(i)] + 1e-12);
      if (u < beta) {
        cost = std::max(cost, (beta - u) / beta);
      } else if ((u - beta) / (1.0 - beta) > 0.5 + 1e-9) {
        cost = std::max(cost, 10.0);
      }
    }
    if (cost < best_cost - 1e-12) {
      best_cost = cost;
      best_phase = candidate;
    }
  }
  phase_ = best_phase;

  for (int i = 0; i < model::kNumLegs; ++i) {
    auto& leg = legs_[static_cast<std::size_t>(i)];
    leg = LegClock{};
    leg.psi = phase_ - gait.offset[static_cast<std::size_t>(i)];
    const double u = frac(leg.psi + 1e-12);
    if (u >= beta - 1e-12) {
      // In the swing window already: swing from the ground, starting now.
      leg.swinging = true;
      leg.swing_duty = beta;
      leg.split = gait.split;
      leg.swing_end = std::floor(leg.psi + 1e-12) + 1.0;
      leg.pending_liftoff = true;
    }
    describe(i, frequency_);
    timing_[static_cast<std::size_t>(i)].lifted_off = false;
    timing_[static_cast<std::size_t>(i)].touched_down = false;
  }
}

void GaitGenerator::setFrequency(double frequency, double frequency_rate) {
  target_frequency_ = frequency;
  frequency_rate_ = frequency_rate;
}

void GaitGenerator::setGait(const GaitSpec& gait, double transition_cycles) {
  if (to_ == nullptr) return;  // not walking: start() takes the gait
  if (&gait == to_) return;
  // The blend starts from the timing in force now, so nothing jumps even when
  // a new gait is asked for in the middle of a transition.
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double now = offsetOf(i);
    double d = gait.offset[k] - now;
    d -= std::round(d);
    base_offset_[k] = now;
    offset_delta_[k] = d;
  }
  base_duty_ = dutyFactor();
  base_split_ = currentSplit();
  to_ = &gait;
  blend_ = 0.0;
  transition_cycles_ = std::max(1.0, transition_cycles);
}

void GaitGenerator::advance(double dt) {
  if (to_ == nullptr || dt <= 0.0) return;
  const double step = frequency_rate_ * dt;
  frequency_ += std::clamp(target_frequency_ - frequency_, -step, step);
  // Offsets move at most (1/2)·f/transition_cycles ≤ f/2 cycles per second.
  const double blend_rate = blend_ < 1.0 ? frequency_ / transition_cycles_ : 0.0;
  blend_ = std::min(1.0, blend_ + blend_rate * dt);
  phase_ += frequency_ * dt;
  const double beta = dutyFactor();

  for (int i = 0; i < model::kNumLegs; ++i) {
    auto& leg = legs_[static_cast<std::size_t>(i)];
    auto& t = timing_[static_cast<std::size_t>(i)];
    t.lifted_off = t.touched_down = false;
    t.event_fraction = 0.0;
    const double psi_old = leg.psi;
    const double psi_new = phase_ - offsetOf(i);
    const double dpsi = psi_new - psi_old;
    leg.psi = psi_new;

    if (leg.pending_liftoff) {
      leg.pending_liftoff = false;
      t.lifted_off = true;
    } else if (!leg.swinging) {
      // Liftoff where ψ crosses n + β.
      const double n_old = std::floor(psi_old - beta), n_new = std::floor(psi_new - beta);
      if (n_new > n_old && !leg.hold) {
        leg.swinging = true;
        leg.swing_duty = beta;
        leg.split = currentSplit();
        leg.swing_end = n_new + beta + (1.0 - beta);  // = n_new + 1
        t.lifted_off = true;
        t.event_fraction = std::clamp((n_new + beta - psi_old) / dpsi, 0.0, 1.0);
      }
    } else if (psi_new >= leg.swing_end) {
      leg.swinging = false;
      t.touched_down = true;
      t.event_fraction = std::clamp((leg.swing_end - psi_old) / dpsi, 0.0, 1.0);
    }
    // The phase rate in closed form: differencing ψ would add rounding noise
    // that looks like a change of speed to the trajectory engine.
    describe(i, frequency_ - (blend_ < 1.0 ? blend_rate * offset_delta_[static_cast<std::size_t>(i)] : 0.0));
  }
}

void GaitGenerator::describe(int i, double phase_rate) {
  const auto& leg = legs_[static_cast<std::size_t>(i)];
  auto& t = timing_[static_cast<std::size_t>(i)];
  const double beta = leg.swinging ? leg.swing_duty : dutyFactor();
  t.stance_duration = dutyFactor() / frequency_;
  t.swing_rate = phase_rate / (1.0 - beta);
  t.split = leg.swinging ? leg.split : currentSplit();
  if (!leg.swinging) {
    t.signal = Signal::Stance;
    t.swing_progress = 0.0;
    t.progress = std::min(1.0, frac(leg.psi + 1e-12) / beta);
    return;
  }
  // Swing progress from the landing phase backwards: s = 1 at swing_end.
  const double s = std::clamp(1.0 - (leg.swing_end - leg.psi) / (1.0 - beta), 0.0, 1.0);
  t.swing_progress = s;
  const auto& sp = t.split;
  if (s < sp.liftoff) {
    t.signal = Signal::Liftoff;
    t.progress = s / sp.liftoff;
  } else if (s < sp.liftoff + sp.midswing) {
    t.signal = Signal::Midswing;
    t.progress = (s - sp.liftoff) / sp.midswing;
  } else {
    t.signal = Signal::Touchdown;
    t.progress = std::min(1.0, (s - sp.liftoff - sp.midswing) / sp.touchdown);
  }
}

}  // namespace leggo::gait
