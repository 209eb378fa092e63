#include "leggo/control/track_hold.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "leggo/model/heading.hpp"
#include "leggo/model/math.hpp"

namespace leggo::control {

trajectory::Twist holdTrack(const TrackHoldParams& p, TrackHoldData& d, const BodyEstimate& e,
                            const trajectory::Twist& command, double scale, double dt) {
  const double heading = model::headingOf(e.orientation);
  if (command.isZero() || !e.valid) {
    d = TrackHoldData{};
    return command;
  }
  const bool first = !d.active;
  if (first) {
    d.active = true;
    d.x = e.position.x();
    d.y = e.position.y();
    d.heading = heading;
  } else {
    // Move the reference by the command walked, along the reference heading.
    d.heading = model::wrapAngle(d.heading + scale * command.wz * dt);
    const double c = std::cos(d.heading), s = std::sin(d.heading);
    d.x += scale * (c * command.vx - s * command.vy) * dt;
    d.y += scale * (s * command.vx + c * command.vy) * dt;
  }
  // The body in the reference's frame: along (dropped) and to the left (e_y).
  const double c = std::cos(d.heading), s = std::sin(d.heading);
  const double dx = e.position.x() - d.x, dy = e.position.y() - d.y;
  const double along = c * dx + s * dy;
  const double left = -s * dx + c * dy;
  d.x += along * c;
  d.y += along * s;
  const double heading_error = model::wrapAngle(d.heading - heading);
  d.heading_error = heading_error;
  d.cross_track = left;

  d.since_update += dt;
  if (first || d.since_update >= p.update_interval) {
    d.since_update = 0.0;
    // The sideways correction, from the reference frame to the body's.
    const double v_left = std::clamp(-p.cross_track_gain * left, -p.max_lateral_speed, p.max_lateral_speed);
    const double wx = -s * v_left, wy = c * v_left;  // world
    const double cb = std::cos(heading), sb = std::sin(heading);
    d.correction.vx = cb * wx + sb * wy;
    d.correction.vy = -sb * wx + cb * wy;
    d.correction.wz = std::clamp(p.heading_gain * heading_error, -p.max_yaw_rate, p.max_yaw_rate);
  }
  trajectory::Twist out = command;
  out.vx += d.correction.vx;
  out.vy += d.correction.vy;
  out.wz += d.correction.wz;
  return out;
}

}  // namespace leggo::control
