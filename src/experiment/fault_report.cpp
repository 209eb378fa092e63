#include "leggo/experiment/fault_report.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "leggo/diagnostics/percentile.hpp"
#include "leggo/model/heading.hpp"
#include "leggo/experiment/support_margin.hpp"

namespace leggo::experiment {

FaultReport::FaultReport(const sim::Faults& faults) {
  for (const sim::Fault& f : faults) {
    Watch w;
    w.fault = f;
    watches_.push_back(std::move(w));
  }
}

void FaultReport::observe(double t, const sim::GroundTruth& truth) {
  const Eigen::Vector2d xy = truth.position.head<2>();
  last_t_ = t;
  last_ = xy;
  double margin = std::nan("");
  if (ticks_++ % kMarginEvery == 0 && !watches_.empty()) {
    std::array<Eigen::Vector2d, model::kNumLegs> feet;
    for (std::size_t i = 0; i < feet.size(); ++i) feet[i] = (truth.position + truth.orientation * truth.tip[i]).head<2>();
    margin = supportMargin(feet, truth.contact, truth.com.head<2>());
  }
  for (Watch& w : watches_) {
    if (std::isfinite(margin)) {
      if (t >= w.fault.t - kBefore && t < w.fault.t) w.margin_before.push_back(margin);
      if (t >= w.fault.t + kSettle) w.margin_after.push_back(margin);
    }
    if (!w.before_set && t >= w.fault.t - kBefore) {
      w.before_set = true;
      w.before = xy;
      w.before_t = t;
    }
    if (w.started || t < w.fault.t) continue;
    w.started = true;
    w.at = xy;
    w.heading = model::headingOf(truth.orientation);
  }
}

namespace {

std::string legName(int leg) { return std::string(model::kLegNames[static_cast<std::size_t>(leg)]); }

}  // namespace

nlohmann::json FaultReport::finish(const control::LegHealthData& health, bool fell) const {
  nlohmann::json faults = nlohmann::json::array();
  std::array<bool, model::kNumLegs> explained{};
  for (const Watch& w : watches_) {
    const sim::Fault& f = w.fault;
    nlohmann::json j;
    j["type"] = std::string(toString(f.type));
    j["t"] = f.t;
    if (sim::onJoint(f.type)) {
      j["leg"] = legName(f.leg);
      j["joint"] = std::string(model::kJointNames[static_cast<std::size_t>(f.joint)]);
      const control::LegHealth& h = health.legs[static_cast<std::size_t>(f.leg)];
      const bool detected = h.failed && h.since >= f.t;
      j["detected"] = detected;
      if (detected) {
        explained[static_cast<std::size_t>(f.leg)] = true;
        j["detection_delay_s"] = h.since - f.t;
        j["detected_as"] = std::string(control::toString(h.reason));
        j["detected_joint"] = std::string(model::kJointNames[static_cast<std::size_t>(h.joint)]);
      }
    } else {
      const bool detected = health.imu_first_lost >= f.t;
      j["detected"] = detected;
      if (detected) j["detection_delay_s"] = health.imu_first_lost - f.t;
    }
    if (w.started && last_t_ > f.t) {
      // Along and across the line the body was on when the fault struck.
      const Eigen::Vector2d dir(std::cos(w.heading), std::sin(w.heading));
      const Eigen::Vector2d moved = last_ - w.at;
      const double along = moved.dot(dir);
      const double across = dir.x() * moved.y() - dir.y() * moved.x();
      j["distance_after_m"] = along;
      j["speed_after_mps"] = along / (last_t_ - f.t);
      const double before = f.t > w.before_t ? (w.at - w.before).norm() / (f.t - w.before_t) : 0.0;
      if (before > 1e-3) j["speed_retained"] = along / (last_t_ - f.t) / before;
      if (along > 0.1) j["heading_deviation_cm_per_m"] = 100.0 * std::abs(across) / along;
    }
    if (!w.margin_before.empty()) j["support_margin_median_before_m"] = diagnostics::percentile(w.margin_before, 0.5);
    if (!w.margin_after.empty()) {
      j["support_margin_median_after_m"] = diagnostics::percentile(w.margin_after, 0.5);
      j["support_margin_p05_after_m"] = diagnostics::percentile(w.margin_after, 0.05);
    }
    j["fell"] = fell;
    faults.push_back(j);
  }
  // Declared failures that no injected fault explains.
  nlohmann::json false_alarms = nlohmann::json::array();
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const control::LegHealth& h = health.legs[static_cast<std::size_t>(leg)];
    if (!h.failed || explained[static_cast<std::size_t>(leg)]) continue;
    false_alarms.push_back({{"leg", legName(leg)},
                            {"joint", std::string(model::kJointNames[static_cast<std::size_t>(h.joint)])},
                            {"reason", std::string(control::toString(h.reason))},
                            {"t", h.since}});
  }
  return {{"faults", faults}, {"false_alarms", false_alarms}};
}

}  // namespace leggo::experiment
