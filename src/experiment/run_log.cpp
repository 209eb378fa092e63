#include "leggo/experiment/run_log.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>

#include "leggo/model/heading.hpp"
#include "leggo/sim/model_builder.hpp"

namespace leggo::experiment {

std::vector<LogColumn> logColumns() {
  std::vector<LogColumn> c;
  auto add = [&](const std::string& name, const char* unit, const char* meaning) { c.push_back({name, unit, meaning}); };
  add("t", "s", "plant time");
  for (const char* a : {"vx", "vy"})
    add(std::string("cmd_") + a, "m/s", "the scenario's command (on a path, the path follower's), body frame");
  add("cmd_wz", "rad/s", "the scenario's command (on a path, the path follower's), yaw rate");
  for (const char* a : {"vx", "vy"}) add(std::string("twist_") + a, "m/s", "the twist the Locomotion Engine applies (ramped, limited)");
  add("twist_wz", "rad/s", "the applied twist, yaw rate");
  for (auto leg : model::kLegNames) add(std::string(leg) + "_signal", "", "gait signal: 0 stance, 1 liftoff, 2 midswing, 3 touchdown");
  for (auto leg : model::kLegNames) {
    const std::string l(leg);
    for (const char* a : {"x", "y", "z"}) add(l + "_cmd_" + a, "m", "commanded tip position, body frame");
    for (const char* a : {"x", "y", "z"}) add(l + "_tip_" + a, "m", "the tip where MuJoCo has it, body frame");
  }
  for (int i = 0; i < model::kNumLegs; ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::string j = config::jointName(i, k);
      add(j + "_tau_cmd", "N·m", "commanded joint torque");
      add(j + "_tau", "N·m", "measured (SEA) joint torque, as the controller reads it");
      add(j + "_q", "rad", "measured joint angle");
      add(j + "_qd", "rad/s", "measured joint velocity");
    }
  }
  for (const char* a : {"x", "y", "z"}) add(std::string("body_") + a, "m", "body frame origin, world (MuJoCo)");
  for (const char* a : {"qw", "qx", "qy", "qz"}) add(std::string("body_") + a, "", "body orientation quaternion, world (MuJoCo)");
  for (const char* a : {"vx", "vy", "vz"}) add(std::string("body_") + a, "m/s", "body velocity, world (MuJoCo)");
  for (const char* a : {"wx", "wy", "wz"}) add(std::string("body_") + a, "rad/s", "body angular velocity, body frame (MuJoCo)");
  for (const char* a : {"qw", "qx", "qy", "qz"}) add(std::string("imu_") + a, "", "IMU orientation quaternion, as sensed");
  for (const char* a : {"gx", "gy", "gz"}) add(std::string("imu_") + a, "rad/s", "IMU angular rate, as sensed");
  for (const char* a : {"ax", "ay", "az"}) add(std::string("imu_") + a, "m/s²", "IMU specific force, as sensed");
  for (auto leg : model::kLegNames) {
    add(std::string(leg) + "_contact", "", "foot on the ground (MuJoCo), 0/1");
    add(std::string(leg) + "_fn", "N", "foot normal force (MuJoCo)");
  }
  add("stance_status", "", "stance force solver: 0 balanced, 1 best effort, 2 unbalanceable, 3 no stance");
  add("limiter", "", "command limiter: 0 none, 1 workspace, 2 joint speed, 3 invalid command");
  add("limit_scale", "", "the limited command over the requested one");
  for (auto leg : model::kLegNames) {
    add(std::string(leg) + "_contact_est", "", "the contact detector's verdict (controller side), 0/1");
    add(std::string(leg) + "_fn_est", "N", "the contact detector's normal force estimate");
  }
  for (const char* a : {"x", "y", "z"}) add(std::string("est_") + a, "m", "state estimate, body position, odometry frame");
  for (const char* a : {"vx", "vy", "vz"}) add(std::string("est_") + a, "m/s", "state estimate, body velocity, odometry frame");
  add("est_yaw", "rad", "state estimate, heading");
  for (const char* a : {"x", "y"})
    add(std::string("map_") + a, "m", "the body in the map frame: the estimate through the map to odom transform");
  add("map_yaw", "rad", "the body's heading in the map frame");
  add("step_frequency", "Hz", "the gait clock's step frequency (0 standing)");
  add("slam_valid", "", "1 while the SLAM payload delivers poses (0 without a payload, before its first pose, in a dropout)");
  for (const char* a : {"x", "y", "z"}) add(std::string("slam_") + a, "m", "the SLAM payload's body position as delivered, map frame");
  add("slam_yaw", "rad", "the SLAM payload's heading as delivered");
  for (auto leg : model::kLegNames) {
    add(std::string(leg) + "_stumble", "", "1 on the tick the stumble reflex found the swinging foot blocked (closed loop)");
    add(std::string(leg) + "_face", "", "foot pressed on a face of the ground, its normal over 45 deg from vertical (MuJoCo), 0/1");
  }
  add("step_found", "m", "the step between the feet's grounds the closed loop's swings rise for (0: even ground)");
  add("electrical_power", "W", "drawn by all drives: motor work (none regenerated) plus copper loss (plant)");
  return c;
}

std::string logHeader() {
  std::string h;
  for (const LogColumn& c : logColumns()) h += (h.empty() ? "" : ",") + c.name;
  return h;
}

namespace {

void appendInteger(std::string& line, long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
}

// Fixed point with 6 decimals through integer conversion: several times
// faster than printf, which matters at 800 rows of ~150 numbers a second.
void appendNumber(std::string& line, double v) {
  if (!std::isfinite(v)) {
    line += "nan";
    return;
  }
  if (std::abs(v) >= 9e12) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, r.ptr);
    return;
  }
  long long scaled = std::llround(v * 1e6);
  if (scaled < 0) {
    line += '-';
    scaled = -scaled;
  }
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, scaled / 1000000);
  line.append(buf, r.ptr);
  line += '.';
  long long f = scaled % 1000000;
  char digits[6];
  for (int i = 5; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + f % 10);
    f /= 10;
  }
  line.append(digits, 6);
}

constexpr std::size_t kBatchRows = 400;  // half a second of control ticks
constexpr std::size_t kMaxPending = 8;   // then the loop waits for the writer

}  // namespace

CsvLogWriter::CsvLogWriter(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) {
    error_ = errno;
    failed_.store(true);
    return;
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  const std::string header = logHeader() + "\n";
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
    error_ = errno;
    failed_.store(true);
  }
  filling_.reserve(kBatchRows);
  writer_ = std::thread([this] { drain(); });
}

CsvLogWriter::~CsvLogWriter() { close(); }

void CsvLogWriter::write(const RunRow& row) {
  if (file_ == nullptr) return;
  filling_.push_back(row);
  if (filling_.size() >= kBatchRows) handOver();
}

void CsvLogWriter::handOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return pending_.size() < kMaxPending; });
  pending_.push_back(std::move(filling_));
  if (!spare_.empty()) {
    filling_ = std::move(spare_.back());
    spare_.pop_back();
  } else {
    filling_ = Batch();
    filling_.reserve(kBatchRows);
  }
  filling_.clear();
  lock.unlock();
  changed_.notify_all();
}

void CsvLogWriter::drain() {
  std::string line;
  line.reserve(4096);
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !pending_.empty() || closing_; });
    if (pending_.empty()) return;  // closing and nothing left
    Batch batch = std::move(pending_.front());
    pending_.erase(pending_.begin());
    lock.unlock();
    changed_.notify_all();
    for (const RunRow& row : batch) {
      formatRow(row, line);
      if (failed_.load()) break;  // the disk is full or gone: stop writing
      if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
        error_ = errno;
        failed_.store(true);
      }
    }
    batch.clear();
    lock.lock();
    spare_.push_back(std::move(batch));
  }
}

std::string CsvLogWriter::error() const { return std::strerror(error_ != 0 ? error_ : EIO); }

bool CsvLogWriter::close() {
  if (file_ == nullptr) return !failed_.load();
  if (!filling_.empty()) handOver();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
  // Flushed to disk before the folder is published, so a crash after the
  // publish cannot leave a short log in a folder marked complete.
  bool good = !failed_.load();
  if (good && (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)) {
    error_ = errno;
    good = false;
  }
  if (std::fclose(file_) != 0 && good) {
    error_ = errno;
    good = false;
  }
  file_ = nullptr;
  failed_.store(!good);
  return good;
}

void formatRow(const RunRow& r, std::string& line_) {
  line_.clear();
  auto num = [&](double v) {
    line_ += ',';
    appendNumber(line_, v);
  };
  appendNumber(line_, r.t);
  num(r.command.vx), num(r.command.vy), num(r.command.wz);
  num(r.twist.vx), num(r.twist.vy), num(r.twist.wz);
  for (int s : r.signal) {
    line_ += ',';
    appendInteger(line_, s);
  }
  for (std::size_t i = 0; i < r.tip.size(); ++i) {
    for (int a = 0; a < 3; ++a) num(r.tip_cmd[i][a]);
    for (int a = 0; a < 3; ++a) num(r.tip[i][a]);
  }
  for (int j = 0; j < plant::kNumJoints; ++j) {
    num(r.tau_cmd[j]), num(r.tau[j]), num(r.q[j]), num(r.qd[j]);
  }
  for (int a = 0; a < 3; ++a) num(r.body_position[a]);
  num(r.body_orientation.w()), num(r.body_orientation.x()), num(r.body_orientation.y()), num(r.body_orientation.z());
  for (int a = 0; a < 3; ++a) num(r.body_velocity[a]);
  for (int a = 0; a < 3; ++a) num(r.body_rate[a]);
  num(r.imu_orientation.w()), num(r.imu_orientation.x()), num(r.imu_orientation.y()), num(r.imu_orientation.z());
  for (int a = 0; a < 3; ++a) num(r.imu_gyro[a]);
  for (int a = 0; a < 3; ++a) num(r.imu_accel[a]);
  for (std::size_t i = 0; i < r.contact.size(); ++i) {
    line_ += r.contact[i] ? ",1" : ",0";
    num(r.normal_force[i]);
  }
  line_ += ',';
  appendInteger(line_, r.stance_status);
  line_ += ',';
  appendInteger(line_, r.limiter);
  line_ += ',';
  appendNumber(line_, r.limit_scale);
  for (std::size_t i = 0; i < r.contact_est.size(); ++i) {
    line_ += r.contact_est[i] ? ",1" : ",0";
    num(r.normal_est[i]);
  }
  for (int a = 0; a < 3; ++a) num(r.est_position[a]);
  for (int a = 0; a < 3; ++a) num(r.est_velocity[a]);
  num(model::headingOf(r.est_orientation));
  num(r.map_pose.x());
  num(r.map_pose.y());
  num(r.map_pose.z());
  num(r.step_frequency);
  line_ += r.slam_valid ? ",1" : ",0";
  for (int a = 0; a < 3; ++a) num(r.slam_position[a]);
  num(r.slam_yaw);
  for (std::size_t i = 0; i < r.stumble.size(); ++i) {
    line_ += r.stumble[i] ? ",1" : ",0";
    line_ += r.face_contact[i] ? ",1" : ",0";
  }
  num(r.step_found);
  num(r.electrical_power);
  line_ += '\n';
}

void rowValues(const RunRow& r, std::vector<double>& v) {
  v.clear();
  v.push_back(r.t);
  v.insert(v.end(), {r.command.vx, r.command.vy, r.command.wz, r.twist.vx, r.twist.vy, r.twist.wz});
  for (int s : r.signal) v.push_back(s);
  for (std::size_t i = 0; i < r.tip.size(); ++i) {
    for (int a = 0; a < 3; ++a) v.push_back(r.tip_cmd[i][a]);
    for (int a = 0; a < 3; ++a) v.push_back(r.tip[i][a]);
  }
  for (int j = 0; j < plant::kNumJoints; ++j) v.insert(v.end(), {r.tau_cmd[j], r.tau[j], r.q[j], r.qd[j]});
  for (int a = 0; a < 3; ++a) v.push_back(r.body_position[a]);
  v.insert(v.end(), {r.body_orientation.w(), r.body_orientation.x(), r.body_orientation.y(), r.body_orientation.z()});
  for (int a = 0; a < 3; ++a) v.push_back(r.body_velocity[a]);
  for (int a = 0; a < 3; ++a) v.push_back(r.body_rate[a]);
  v.insert(v.end(), {r.imu_orientation.w(), r.imu_orientation.x(), r.imu_orientation.y(), r.imu_orientation.z()});
  for (int a = 0; a < 3; ++a) v.push_back(r.imu_gyro[a]);
  for (int a = 0; a < 3; ++a) v.push_back(r.imu_accel[a]);
  for (std::size_t i = 0; i < r.contact.size(); ++i) v.insert(v.end(), {r.contact[i] ? 1.0 : 0.0, r.normal_force[i]});
  v.insert(v.end(), {static_cast<double>(r.stance_status), static_cast<double>(r.limiter), r.limit_scale});
  for (std::size_t i = 0; i < r.contact_est.size(); ++i) v.insert(v.end(), {r.contact_est[i] ? 1.0 : 0.0, r.normal_est[i]});
  for (int a = 0; a < 3; ++a) v.push_back(r.est_position[a]);
  for (int a = 0; a < 3; ++a) v.push_back(r.est_velocity[a]);
  v.push_back(model::headingOf(r.est_orientation));
  v.insert(v.end(), {r.map_pose.x(), r.map_pose.y(), r.map_pose.z()});
  v.push_back(r.step_frequency);
  v.push_back(r.slam_valid ? 1.0 : 0.0);
  for (int a = 0; a < 3; ++a) v.push_back(r.slam_position[a]);
  v.push_back(r.slam_yaw);
  for (std::size_t i = 0; i < r.stumble.size(); ++i) v.insert(v.end(), {r.stumble[i] ? 1.0 : 0.0, r.face_contact[i] ? 1.0 : 0.0});
  v.push_back(r.step_found);
  v.push_back(r.electrical_power);
}

}  // namespace leggo::experiment
