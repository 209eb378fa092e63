#pragma once
// A joint's absolute encoder as a drive reports it: the angle quantized to
// the encoder's counts, and the velocity as successive readings' difference
// over the control period through a first-order low-pass filter (not the
// true velocity). Plain arithmetic, one call per control tick.

#include <cmath>
#include "leggo/model/math.hpp"

namespace leggo::sim {

class JointEncoder {
 public:
  /// `bits` per turn (0: exact angle); `filter_hz` for the velocity (0: no
  /// velocity from differences — the caller uses the true one); `rate` Hz.
  JointEncoder(int bits, double filter_hz, double rate)
      : quantum_(bits > 0 ? 2.0 * model::kPi / std::ldexp(1.0, bits) : 0.0),
        alpha_(filter_hz > 0.0 ? model::lowPassGain(filter_hz, 1.0 / rate) : 1.0),
        rate_(rate) {}

  /// The quantized angle, rad.
  double quantize(double q) const { return quantum_ > 0.0 ? quantum_ * std::round(q / quantum_) : q; }

  /// Take this tick's reading (already quantized); returns the filtered velocity, rad/s.
  double update(double reading) {
    const double raw = primed_ ? (reading - last_) * rate_ : 0.0;
    last_ = reading;
    primed_ = true;
    velocity_ += alpha_ * (raw - velocity_);
    return velocity_;
  }

  void reset() {
    primed_ = false;
    velocity_ = 0.0;
  }
  double quantum() const { return quantum_; }  ///< rad per count; 0: exact

 private:
  double quantum_;
  double alpha_;
  double rate_;
  double last_ = 0.0;
  double velocity_ = 0.0;
  bool primed_ = false;
};

}  // namespace leggo::sim
