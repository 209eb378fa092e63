#include "leggo/runtime/health_diagnostics.hpp"

#include <cstdio>

namespace leggo::runtime {
namespace {

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", t);
  return b;
}

// "no state from the plant for 2.500 s": what a stale status says.
std::string staleFor(double silent_for) { return "stale: no state from the plant for " + seconds(silent_for) + " s"; }

ros::DiagnosticStatus legStatus(const control::LegHealth& h, int leg, bool parked, double silent_for) {
  ros::DiagnosticStatus d;
  const std::string name(model::kLegNames[static_cast<std::size_t>(leg)]);
  d.name = "leggo: leg " + name;
  d.hardware_id = name;
  if (silent_for >= 0.0) {
    d.level = ros::DiagnosticStatus::kStale;
    d.message = staleFor(silent_for) + (h.failed ? " (last known: failed)" : " (last known: ok)");
    d.values = {{"health", "stale"}, {"last_known", h.failed ? "failed" : "ok"}, {"silent_s", seconds(silent_for)}};
    return d;
  }
  if (!h.failed) {
    d.level = ros::DiagnosticStatus::kOk;
    d.message = "ok";
    d.values = {{"health", "ok"}};
    return d;
  }
  const std::string joint =
      h.joint >= 0 ? std::string(model::kJointNames[static_cast<std::size_t>(h.joint)]) : std::string("leg");
  const std::string reason(control::toString(h.reason));
  d.level = ros::DiagnosticStatus::kError;
  d.message = "failed at " + seconds(h.since) + " s: " + joint + ", " + reason +
              (parked ? "; parked, walking on five" : "; not parked");
  d.values = {{"health", "failed"},
              {"reason", reason},
              {"joint", joint},
              {"since_s", seconds(h.since)},
              {"parked", parked ? "true" : "false"}};
  return d;
}

ros::DiagnosticStatus imuStatus(const control::LegHealthData& h, double silent_for) {
  ros::DiagnosticStatus d;
  d.name = "leggo: imu";
  d.hardware_id = "imu";
  if (silent_for >= 0.0) {
    d.level = ros::DiagnosticStatus::kStale;
    d.message = staleFor(silent_for);
    d.values = {{"health", "stale"}, {"silent_s", seconds(silent_for)}};
    return d;
  }
  d.level = h.imu_ok ? ros::DiagnosticStatus::kOk : ros::DiagnosticStatus::kError;
  d.message = h.imu_ok ? "samples arriving" : "no sample since " + seconds(h.imu_since) + " s";
  d.values = {{"health", h.imu_ok ? "ok" : "lost"}};
  if (h.imu_first_lost >= 0.0) d.values.push_back({"first_lost_s", seconds(h.imu_first_lost)});
  return d;
}

ros::DiagnosticStatus robotStatus(const HealthSnapshot& s) {
  ros::DiagnosticStatus d;
  d.name = "leggo: robot";
  d.hardware_id = s.robot;
  const std::string state = toString(s.state);
  switch (s.state) {
    case RobotState::Degraded:
      d.level = ros::DiagnosticStatus::kWarn;
      d.message = "degraded: walking on five legs";
      break;
    case RobotState::EStop:
      d.level = ros::DiagnosticStatus::kError;
      d.message = std::string("e-stop: ") + s.stop_reason;
      break;
    default:
      d.level = ros::DiagnosticStatus::kOk;
      d.message = state;
  }
  d.values = {{"state", state}, {"failed_legs", std::to_string(s.health->failed_legs)}};
  return d;
}

}  // namespace

ros::DiagnosticArray healthDiagnostics(const HealthSnapshot& s) {
  ros::DiagnosticArray a;
  a.header.stamp = ros::Time::fromSeconds(s.time);
  a.status.push_back(robotStatus(s));
  for (int leg = 0; leg < model::kNumLegs; ++leg)
    a.status.push_back(
        legStatus(s.health->legs[static_cast<std::size_t>(leg)], leg, leg == s.parked_leg, s.plant_silent_for));
  a.status.push_back(imuStatus(*s.health, s.plant_silent_for));
  return a;
}

std::string healthSignature(const HealthSnapshot& s) {
  std::string sig = toString(s.state);
  sig += s.health->imu_ok ? " imu" : " no-imu";
  for (const control::LegHealth& h : s.health->legs) sig += h.failed ? " F" + std::to_string(static_cast<int>(h.reason)) : " ok";
  sig += " parked " + std::to_string(s.parked_leg);
  if (s.plant_silent_for >= 0.0) sig += " stale";
  return sig;
}

bool DiagnosticsSchedule::due(double now, const std::string& signature) {
  if (signature == last_ && now < next_) return false;
  last_ = signature;
  next_ = now + interval_;
  return true;
}

}  // namespace leggo::runtime
