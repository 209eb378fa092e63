#include "leggo/runtime/shm_plant.hpp"

#include <cmath>
#include <cstdio>

#include "leggo/diagnostics/percentile.hpp"
#include "leggo/hardware/plant_wire.hpp"

namespace leggo::runtime {

using hardware::monotonicNanoseconds;


ShmPlant::ShmPlant(const std::string& link_name, double period, int timeout_periods, double first_state_wait_s,
                   std::size_t expected_ticks)
    : link_name_(link_name), period_(period),
      timeout_ns_(std::llround(static_cast<double>(timeout_periods) * period * 1e9)),
      timeout_periods_(timeout_periods) {
  hardware::joinSharedMemory("leggo-serve");
  link_ = std::make_unique<hardware::ControllerLink>(link_name);
  state_age_us_.reserve(expected_ticks);
  compute_us_.reserve(expected_ticks);
  // A driver must be there before serve builds the rest (DDS, the URDF);
  // the loop's first tick then takes the newest state, not this one.
  if (link_->waitState(first_state_wait_s) == nullptr)
    throw hardware::LinkError("no driver answered on link '" + link_name + "' within " +
                              std::to_string(static_cast<int>(first_state_wait_s)) +
                              " s: start `leggo sim-driver SCENARIO` (or the robot's driver) with the same --link"
                              " (if one runs and a process on the link crashed before, restart iox-roudi)");
}

const plant::PlantState* ShmPlant::next() {
  std::int64_t now = monotonicNanoseconds();
  if (senders_.twoSenders()) return damp();  // no state can be trusted: stopped for good
  // The first tick: serve's set-up since the first state (DDS, the URDF) is
  // not the driver's silence, so its clock starts now; what queued meanwhile
  // is old: take the newest, and count the link from here.
  if (!started_) {
    started_ = true;
    last_arrival_ns_ = now;
    const hardware::StateMessage* m = link_->waitState(0.0);
    at_start_ = link_->counters();
    if (m != nullptr) {
      hardware::fromWire(*m, state_);
      answers_ = m->sequence;
      return &state_;
    }
  }
  // Silent: keep listening one period at a time (the loop goes on publishing
  // and answering with damping); else until the newest state would be too old.
  const std::int64_t deadline = silent_ ? now + std::llround(period_ * 1e9) : last_arrival_ns_ + timeout_ns_;
  while (now < deadline) {
    const hardware::StateMessage* m = link_->waitState(1e-9 * static_cast<double>(deadline - now));
    now = monotonicNanoseconds();
    if (m == nullptr) continue;
    if (twoSenders(now)) return damp();
    hardware::fromWire(*m, state_);
    answers_ = m->sequence;
    last_arrival_ns_ = now;
    if (state_age_us_.size() < state_age_us_.capacity())
      state_age_us_.push_back(1e-3 * static_cast<double>(now - m->stamp_ns));
    if (silent_) {
      silent_ = false;
      ++resumptions_;
    }
    return &state_;
  }
  if (!silent_) {
    silent_ = true;
    const double after = 1e-9 * static_cast<double>(now - last_arrival_ns_);
    last_silence_after_ = after;
    // The first silence is the stop reason (EStop holds; the state machine keeps this text).
    if (silences_++ == 0) {
      first_silence_after_ = after;
      std::snprintf(reason_, sizeof reason_, "driver silent: no joint state on link '%s' for %.2f ms (%.1f periods)",
                    link_name_.c_str(), 1e3 * after, after / period_);
    }
  }
  return damp();
}

// Ask the drives to damp, in case they still listen.
const plant::PlantState* ShmPlant::damp() {
  if (hardware::CommandMessage* c = link_->loanCommand()) {
    *c = hardware::CommandMessage{};
    c->mode = hardware::CommandMode::Damp;
    c->answers = answers_;
    link_->publishCommand();
  }
  return nullptr;
}

bool ShmPlant::twoSenders(std::int64_t now) {
  if (!senders_.update(link_->counters().restarts, now)) return false;
  std::snprintf(reason_, sizeof reason_,
                "two drivers on link '%s': their states' sequence numbers interleave (%d restarts within 1 s); "
                "stop one of them",
                link_name_.c_str(), senders_.restartsInWindow());
  return true;
}

void ShmPlant::apply(const plant::JointCommand& command) {
  hardware::CommandMessage* c = link_->loanCommand();
  if (c == nullptr) return;  // counted by the link
  hardware::toWire(command, *c);
  c->mode = hardware::CommandMode::Torque;
  c->answers = answers_;
  c->stamp_ns = 0;  // the link stamps it as it goes
  link_->publishCommand();
  if (compute_us_.size() < compute_us_.capacity())
    compute_us_.push_back(1e-3 * static_cast<double>(monotonicNanoseconds() - last_arrival_ns_));
}

void ShmPlant::printSummary() const {
  hardware::LinkCounters c = link_->counters();
  // Since the loop began (serve's set-up after the first state is not the link's fault).
  c.received -= at_start_.received;
  c.superseded -= at_start_.superseded;
  c.lost -= at_start_.lost;
  c.wrong_version -= at_start_.wrong_version;
  c.restarts -= at_start_.restarts;
  const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  std::printf("  hardware link '%s' (iceoryx), since the loop began: %llu states received (%llu lost in sequence gaps, %llu superseded, "
              "%llu wrong version, %llu driver restarts), %llu commands sent (%llu not sent: no free chunk)\n",
              link_name_.c_str(), u(c.received), u(c.lost), u(c.superseded), u(c.wrong_version), u(c.restarts),
              u(c.sent), u(c.loan_failures));
  using diagnostics::percentile;
  if (!state_age_us_.empty())
    std::printf("  state age when the tick took it: p50 %.1f us, p99 %.1f us, max %.1f us; tick (state in → command "
                "out): p50 %.1f us, p99 %.1f us, max %.1f us\n",
                percentile(state_age_us_, 0.5), percentile(state_age_us_, 0.99), percentile(state_age_us_, 1.0),
                percentile(compute_us_, 0.5), percentile(compute_us_, 0.99), percentile(compute_us_, 1.0));
  if (silences_ > 0) {
    std::printf("  driver silent (no state for %.0f periods) %llu times, %llu resumed; the first stopped the robot "
                "%.2f ms (%.2f periods) after its last state\n",
                timeout_periods_, u(silences_), u(resumptions_), 1e3 * first_silence_after_,
                first_silence_after_ / period_);
    if (silent_)
      std::printf("  driver lost: silent at the end; that silence was noticed %.2f ms (%.2f periods) after its last "
                  "state\n",
                  1e3 * last_silence_after_, last_silence_after_ / period_);
  }
}

void ShmPlant::release(int exit_code) {
  hardware::closeLinkWithin(hardware::kLinkCloseGrace, exit_code, "leggo serve", [this] { link_.reset(); });
}

}  // namespace leggo::runtime
