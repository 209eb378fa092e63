#pragma once
// What watches a simulated run tick by tick (scenario_runner.cpp's loop):
// the logs, the video, the notices, the progress bar, the fault report. The
// loop steps the controller and the plant and makes each tick's row; every
// observer sees it, and none of them changes the run.

#include <chrono>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "leggo/control/controller.hpp"
#include "leggo/experiment/fault_report.hpp"
#include "leggo/experiment/hdf5_log.hpp"
#include "leggo/experiment/mcap_log.hpp"
#include "leggo/experiment/path_progress.hpp"
#include "leggo/experiment/run_log.hpp"
#include "leggo/experiment/video_recorder.hpp"
#include "leggo/locomotion/command_limit.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::experiment {

/// One tick, after the plant's step.
struct TickView {
  const RunRow& row;
  const sim::GroundTruth& truth;
  const control::Controller& controller;
  sim::Simulator& sim;  ///< mutable for MuJoCo's renderer (mjv_updateScene takes mjData*), not for the run
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void observe(const TickView& tick) = 0;
  /// False stops the run: what it writes cannot be kept (a full disk).
  virtual bool ok() const { return true; }
};

/// log.csv, log.h5 and/or log.mcap in the staging folder.
class RunLogs final : public RunObserver {
 public:
  /// Opens the logs asked for; io::OutputError when one cannot be written.
  RunLogs(const std::filesystem::path& staged, bool csv, bool hdf5, bool mcap, const model::RobotModel& robot);
  void observe(const TickView& tick) override;
  bool ok() const override;
  /// Closes them; io::OutputError naming `target` as unchanged when a close fails.
  void close(const std::filesystem::path& target);
  bool csv() const { return csv_ != nullptr; }
  bool hdf5() const { return h5_ != nullptr; }

 private:
  std::filesystem::path staged_;
  std::unique_ptr<CsvLogWriter> csv_;
  std::unique_ptr<Hdf5LogWriter> h5_;
  std::unique_ptr<McapLog> mcap_;
};

/// video.mp4, where a renderer and ffmpeg are there.
class RunVideo final : public RunObserver {
 public:
  /// `error` is set (and no video made) when recording cannot start.
  RunVideo(const sim::Simulator& sim, const std::filesystem::path& staged, std::string& error);
  void observe(const TickView& tick) override;
  /// Encodes it; its frames, or `error` set (and the cut video removed).
  int finish(std::string& error);

 private:
  std::filesystem::path file_;
  std::unique_ptr<VideoRecorder> video_;
};

/// One line when the command starts or stops being limited (and by what), a
/// leg fails or the IMU is lost or back, or the closed loop raises the step
/// frequency — as `leggo gait` says them. A limit or a frequency that keeps
/// changing (the closed loop's command moves every tick) is said once, then
/// summarised every kLimitSummary seconds of simulated time and at the end.
class RunNotices final : public RunObserver {
 public:
  static constexpr double kLimitSummary = 10.0;  ///< s of simulated time
  RunNotices(std::function<void(const std::string&)> notice, double step_frequency)
      : notice_(std::move(notice)), last_target_(step_frequency) {}
  void observe(const TickView& tick) override;
  /// The summary of limit changes not yet said, if any.
  void finish(double t);

 private:
  void limitChanged(const locomotion::CommandLimit& limit, double t);
  void summarise(double t);
  std::function<void(const std::string&)> notice_;
  locomotion::Limiter last_limiter_ = locomotion::Limiter::None;
  double last_scale_ = 1.0;
  /// One kind of notice: said at once, unless one was said within
  /// kLimitSummary; then counted, with its value's range, for a summary.
  struct Throttle {
    double said = -1e9;  ///< s, when a notice or summary of this kind was last said
    int unsaid = 0;      ///< changes since then
    double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
    /// True (and the time kept) when a change at t may be said now.
    bool sayNow(double t);
    void count(double value);
    bool summaryDue(double t) const { return unsaid > 0 && t - said >= kLimitSummary; }
    void summarised(double t) { *this = Throttle{t}; }
  };
  Throttle limits_;  // the limiter's scale
  locomotion::CommandLimit latest_{};
  double last_target_;
  void frequencyChanged(const locomotion::LocomotionData& loco, double t);
  void summariseFrequency(double t);
  Throttle frequency_;  // the step frequency's target, Hz
  int failed_legs_ = 0;
  bool imu_ok_ = true;
};

/// The progress callback, at most every 250 ms of wall time: (simulated
/// time s, progress along the commanded path m, simulated seconds per wall
/// second).
class RunProgress final : public RunObserver {
 public:
  RunProgress(const PathProgress& path, std::function<void(double, double, double)> progress)
      : path_(path), progress_(std::move(progress)), start_(std::chrono::steady_clock::now()), last_(start_) {}
  void observe(const TickView& tick) override;

 private:
  const PathProgress& path_;
  std::function<void(double, double, double)> progress_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// The fault report's view of the run (fault_report.hpp).
class RunFaults final : public RunObserver {
 public:
  explicit RunFaults(FaultReport& report) : report_(report) {}
  void observe(const TickView& tick) override { report_.observe(tick.sim.time(), tick.truth); }

 private:
  FaultReport& report_;
};

/// "RL failed at 15.23 s (tibia, torque_tracking)" for each leg newly failed;
/// the IMU's loss or return.
std::string healthNotice(const control::LegHealthData& h, int failed_before, bool imu_before);

}  // namespace leggo::experiment
