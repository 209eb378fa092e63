#include "leggo/experiment/run_observers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

#include "leggo/experiment/run_recorder.hpp"
#include "leggo/io/output_file.hpp"

namespace leggo::experiment {

namespace fs = std::filesystem;

RunLogs::RunLogs(const fs::path& staged, bool csv, bool hdf5, bool mcap, const model::RobotModel& robot)
    : staged_(staged) {
  if (csv) {
    csv_ = std::make_unique<CsvLogWriter>((staged / "log.csv").string());
    if (!csv_->ok()) throw io::OutputError("cannot write " + (staged / "log.csv").string() + ": " + csv_->error());
  }
  if (hdf5) {
    h5_ = std::make_unique<Hdf5LogWriter>((staged / "log.h5").string());
    if (!h5_->ok()) throw io::OutputError("cannot write log.h5: " + h5_->error());
  }
  if (mcap) mcap_ = std::make_unique<McapLog>(staged / "log.mcap", robot);
}

void RunLogs::observe(const TickView& tick) {
  if (csv_) csv_->write(tick.row);
  if (h5_) h5_->write(tick.row);
  if (mcap_) mcap_->write(tick.row, tick.controller.health());
}

bool RunLogs::ok() const { return (!csv_ || csv_->ok()) && (!h5_ || h5_->ok()) && (!mcap_ || mcap_->ok()); }

void RunLogs::close(const fs::path& target) {
  if (csv_ && !csv_->close()) {
    throw io::OutputError("cannot write " + (staged_ / "log.csv").string() + ": " + csv_->error() +
                          "; nothing was published, " + target.string() + " is unchanged");
  }
  if (h5_ && !h5_->close()) {
    throw io::OutputError("cannot write log.h5: " + h5_->error() + "; nothing was published, " + target.string() +
                          " is unchanged");
  }
  if (mcap_) {
    try {
      mcap_->close();
    } catch (const io::OutputError& e) {
      throw io::OutputError(std::string(e.what()) + "; nothing was published, " + target.string() + " is unchanged");
    }
  }
}

RunVideo::RunVideo(const sim::Simulator& sim, const fs::path& staged, std::string& error)
    : file_(staged / "video.mp4") {
  try {
    video_ = std::make_unique<VideoRecorder>(sim.model(), file_.string());
  } catch (const VideoError& e) {
    error = e.what();
  }
}

// The frame's overlay: time, speed walked and commanded, the gait's
// frequency and what the controller is doing (limited, a leg lost).
void RunVideo::observe(const TickView& tick) {
  if (!video_ || !video_->due(tick.sim.data()->time)) return;
  const RunRow& r = tick.row;
  const double walked = std::hypot(tick.truth.linear_velocity.x(), tick.truth.linear_velocity.y());
  const double asked = std::hypot(r.command.vx, r.command.vy);
  std::string state = r.step_frequency > 0.0 ? "walking" : "standing";
  const int parked = tick.controller.parkedLeg();
  if (parked >= 0) state += " on five legs (" + std::string(model::kLegNames[static_cast<std::size_t>(parked)]) + " failed)";
  if (r.limiter != 0) state += " - command limited";
  char values[256];
  std::snprintf(values, sizeof values, "%.1f s\n%.2f m/s (asked %.2f)\n%.2f Hz\n%s", r.t, walked, asked, r.step_frequency,
                state.c_str());
  video_->capture(tick.sim.model(), tick.sim.data(), "time\nspeed\nsteps\nstate", values);
}

int RunVideo::finish(std::string& error) {
  if (!video_) return 0;
  const int frames = video_->frames();
  if (!video_->finish()) {
    error = "ffmpeg failed to encode the video";
    std::error_code ec;
    fs::remove(file_, ec);  // a cut video is no result
  }
  video_.reset();
  return frames;
}

void RunNotices::observe(const TickView& tick) {
  const control::Controller& controller = tick.controller;
  const double t = tick.row.t;
  // A scale that drifts by under 1 % is no news.
  const locomotion::CommandLimit& limit = controller.locomotionOutput().limit;
  if (limit.limiter != last_limiter_ || std::abs(limit.scale - last_scale_) > 0.01) {
    if (limit.clamped() || last_limiter_ != locomotion::Limiter::None) limitChanged(limit, t);
    last_limiter_ = limit.limiter;
    last_scale_ = limit.scale;
  }
  if (limits_.summaryDue(t)) summarise(t);
  const control::LegHealthData& health = controller.health();
  if (health.failed_legs != failed_legs_ || health.imu_ok != imu_ok_) {
    if (notice_) notice_(healthNotice(health, failed_legs_, imu_ok_));
    failed_legs_ = health.failed_legs;
    imu_ok_ = health.imu_ok;
  }
  const locomotion::LocomotionData& loco = controller.locomotionData();
  if (std::abs(loco.step_target - last_target_) > 0.02) frequencyChanged(loco, t);
  if (frequency_.summaryDue(t)) summariseFrequency(t);
}

// Said at once, unless one was said within kLimitSummary: a path follower's
// twist moves every tenth of a second, and the target with it.
void RunNotices::frequencyChanged(const locomotion::LocomotionData& loco, double t) {
  last_target_ = loco.step_target;
  if (frequency_.sayNow(t)) {
    if (notice_) notice_(frequencyNotice(loco.frequency, loco.step_target, t));
  } else {
    frequency_.count(loco.step_target);
  }
}

void RunNotices::summariseFrequency(double t) {
  if (notice_) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "t = %.3f s: the step frequency's target changed %d more times since t = %.3f s (%.3f to %.3f Hz); "
                  "now %.3f Hz", t, frequency_.unsaid, frequency_.said, frequency_.low, frequency_.high, last_target_);
    notice_(line);
  }
  frequency_.summarised(t);
}

bool RunNotices::Throttle::sayNow(double t) {
  if (t - said < kLimitSummary) return false;
  said = t;
  return true;
}

void RunNotices::Throttle::count(double value) {
  ++unsaid;
  low = std::min(low, value);
  high = std::max(high, value);
}

void RunNotices::limitChanged(const locomotion::CommandLimit& limit, double t) {
  if (limits_.sayNow(t)) {
    if (notice_) notice_(limitNotice(limit, t));
    return;
  }
  limits_.count(limit.scale);
  latest_ = limit;
}

void RunNotices::summarise(double t) {
  if (notice_) {
    char head[160];
    std::snprintf(head, sizeof head, "t = %.3f s: the limit changed %d more times since t = %.3f s (scale %.3f to %.3f); now ",
                  t, limits_.unsaid, limits_.said, limits_.low, limits_.high);
    const std::string now = limitNotice(latest_, t);
    notice_(head + now.substr(now.find(": ") + 2));  // its own "t = …: " left out
  }
  limits_.summarised(t);
}

void RunNotices::finish(double t) {
  if (limits_.unsaid > 0) summarise(t);
  if (frequency_.unsaid > 0) summariseFrequency(t);
}

void RunProgress::observe(const TickView& tick) {
  if (!progress_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ <= std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  progress_(tick.row.t, path_.progress(), wall > 0 ? tick.row.t / wall : 0.0);
}

std::string healthNotice(const control::LegHealthData& h, int failed_before, bool imu_before) {
  std::string line;
  if (h.failed_legs != failed_before) {
    for (int i = 0; i < model::kNumLegs; ++i) {
      const control::LegHealth& leg = h.legs[static_cast<std::size_t>(i)];
      if (!leg.failed) continue;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s failed at %.2f s (%s, %s)", line.empty() ? "" : "; ",
                    std::string(model::kLegNames[static_cast<std::size_t>(i)]).c_str(), leg.since,
                    std::string(model::kJointNames[static_cast<std::size_t>(leg.joint)]).c_str(),
                    std::string(control::toString(leg.reason)).c_str());
      line += buf;
    }
  }
  if (h.imu_ok != imu_before) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%sIMU %s at %.2f s", line.empty() ? "" : "; ", h.imu_ok ? "back" : "lost",
                  h.imu_since);
    line += buf;
  }
  return "leg health: " + line;
}

}  // namespace leggo::experiment
