#pragma once
// One row of a run's log (log.csv, one row per control tick), the CSV writer
// and the header. The columns, their units and frames are documented once,
// in the README's log.csv section (a test checks a run's header against it).

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::experiment {

struct RunRow {
  double t = 0.0;
  trajectory::Twist command, twist;
  std::array<int, model::kNumLegs> signal{};
  std::array<Eigen::Vector3d, model::kNumLegs> tip_cmd, tip;
  plant::JointVector tau_cmd, tau, q, qd;
  Eigen::Vector3d body_position, body_velocity, body_rate;
  Eigen::Quaterniond body_orientation;
  Eigen::Quaterniond imu_orientation;
  Eigen::Vector3d imu_gyro, imu_accel;
  std::array<bool, model::kNumLegs> contact{};
  std::array<double, model::kNumLegs> normal_force{};
  int stance_status = 0;
  int limiter = 0;           ///< locomotion::Limiter of the command in force (0: not limited)
  double limit_scale = 1.0;  ///< the limited command over the requested one
  std::array<bool, model::kNumLegs> contact_est{};     ///< the contact detector's verdict (controller side)
  std::array<double, model::kNumLegs> normal_est{};    ///< N, its estimated normal force
  // The state estimator's body state (controller side, odometry frame).
  Eigen::Vector3d est_position = Eigen::Vector3d::Zero(), est_velocity = Eigen::Vector3d::Zero();
  Eigen::Quaterniond est_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d map_pose = Eigen::Vector3d::Zero();  ///< the body in the map frame: x, y (m), yaw (rad)
  double step_frequency = 0.0;  ///< Hz, the gait clock's (0 standing)
  // The SLAM payload's pose as delivered (plant profile `slam`; never valid without one).
  bool slam_valid = false;
  Eigen::Vector3d slam_position = Eigen::Vector3d::Zero();
  double slam_yaw = 0.0;
  std::array<bool, model::kNumLegs> face_contact{};  ///< MuJoCo: the foot pressed on a riser or a rock's side
  bool wall_contact = false;  ///< MuJoCo: any part of the robot touches a tunnel's wall (metrics, not logged)
  std::array<bool, model::kNumLegs> stumble{};  ///< the stumble reflex found the swinging foot blocked this tick
  double step_found = 0.0;  ///< m, the step the swings rise for (swing_adaptation.hpp)
  double electrical_power = 0.0;  ///< W, all drives together (SeaActuator::electricalPower)
};

/// One column of log.csv: its name, unit ("" for none) and meaning. The
/// header and the run folder's log_columns.json both come from this list.
struct LogColumn {
  std::string name;
  std::string unit;
  std::string meaning;
};
std::vector<LogColumn> logColumns();
std::string logHeader();

/// Formats one row as a CSV line (fixed point, 6 decimals), newline included.
void formatRow(const RunRow& row, std::string& line);
/// The same row's values in the same column order, as numbers (log.h5, hdf5_log.hpp).
/// Kept beside formatRow(): the two must list the columns alike (cli.log_hdf5 compares them).
void rowValues(const RunRow& row, std::vector<double>& out);

/// Streams rows to a file. Formatting and writing run on a thread of their
/// own: the closed loop only copies each row into a batch, and hands full
/// batches over (one lock and wake-up per batch, not per row). The file gets
/// the rows in order, byte for byte as formatRow() makes them.
class CsvLogWriter {
 public:
  explicit CsvLogWriter(const std::string& path);
  ~CsvLogWriter();
  CsvLogWriter(const CsvLogWriter&) = delete;
  CsvLogWriter& operator=(const CsvLogWriter&) = delete;
  bool ok() const { return !failed_.load(); }  ///< false once any write failed (e.g. a full disk)
  void write(const RunRow& row);
  bool close();  ///< drain, flush to disk and close; false on any write error
  std::string error() const;  ///< why the first write failed (strerror)

 private:
  void drain();

  using Batch = std::vector<RunRow>;
  void handOver();

  std::FILE* file_ = nullptr;
  Batch filling_;                 // the loop's, no lock
  std::vector<Batch> pending_;    // guarded by mutex_, oldest first
  std::vector<Batch> spare_;      // guarded by mutex_: emptied batches to reuse
  bool closing_ = false;
  std::atomic<bool> failed_{false};  // set by the writer thread, read by the loop
  int error_ = 0;                     // errno of the first failure
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread writer_;
};

}  // namespace leggo::experiment
