#pragma once
// log.mcap (`leggo run --log mcap`): the run as ROS 2 messages in an MCAP
// file, as rosbag2 records them, so Foxglove opens it and `ros2 bag play`
// replays it. Topics, at 100 Hz of simulated time unless said:
//   /tf (odom -> base_link, the estimate), /tf_static (once: base_link ->
//   imu, each tibia -> its tip), /joint_states, /imu, /odom (the estimate),
//   /ground_truth/odom (the simulator's), /cmd_vel (the scenario's
//   command), /foot_contacts (leggo_msgs/FootContacts: detector and truth),
//   /diagnostics (each leg's health, 1 Hz).
// Every value is the log row's (run_log.hpp): the same numbers log.csv
// prints with 6 decimals. The ROS 2 message definitions travel in the
// file's schemas.

#include <filesystem>
#include <memory>

#include "leggo/experiment/run_log.hpp"
#include "leggo/io/mcap_writer.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/control/leg_health.hpp"
#include "leggo/ros/ros_messages.hpp"

namespace leggo::experiment {

class McapLog {
 public:
  /// Creates `path`; io::OutputError when it cannot be.
  McapLog(const std::filesystem::path& path, const model::RobotModel& robot);
  /// The row of one control tick (every `kEvery`-th is written).
  void write(const RunRow& row, const control::LegHealthData& health);
  bool ok() const { return mcap_.ok(); }
  /// The summary and the footer; io::OutputError when the file is not whole.
  void close() { mcap_.close(); }

  static constexpr int kEvery = 8;  ///< ticks per message: 100 Hz at the 800 Hz control rate

 private:
  void put(std::uint16_t channel, double t);
  io::McapWriter mcap_;
  ros::Bytes bytes_;
  long ticks_ = 0;
  double last_diagnostics_ = -1e9;
  std::uint16_t tf_, tf_static_, joints_, imu_, odom_, truth_, cmd_, contacts_, diagnostics_;
  ros::JointState joint_state_;
  ros::TFMessage fixed_frames_;
};

}  // namespace leggo::experiment
