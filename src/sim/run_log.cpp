#include "leggo/sim/run_log.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>

#include "leggo/model/heading.hpp"
#include "leggo/sim/model_builder.hpp"

namespace leggo::sim {

std::string logHeader() {
  std::string h = "t,cmd_vx,cmd_vy,cmd_wz,twist_vx,twist_vy,twist_wz";
  for (auto leg : model::kLegNames) h += "," + std::string(leg) + "_signal";
  for (auto leg : model::kLegNames) {
    const std::string l(leg);
    h += "," + l + "_cmd_x," + l + "_cmd_y," + l + "_cmd_z," + l + "_tip_x," + l + "_tip_y," + l + "_tip_z";
  }
  for (int i = 0; i < model::kNumLegs; ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::string j = jointName(i, k);
      h += "," + j + "_tau_cmd," + j + "_tau," + j + "_q," + j + "_qd";
    }
  }
  h += ",body_x,body_y,body_z,body_qw,body_qx,body_qy,body_qz,body_vx,body_vy,body_vz,body_wx,body_wy,body_wz";
  h += ",imu_qw,imu_qx,imu_qy,imu_qz,imu_gx,imu_gy,imu_gz,imu_ax,imu_ay,imu_az";
  for (auto leg : model::kLegNames) h += "," + std::string(leg) + "_contact," + std::string(leg) + "_fn";
  h += ",stance_status,limiter,limit_scale";
  for (auto leg : model::kLegNames) h += "," + std::string(leg) + "_contact_est," + std::string(leg) + "_fn_est";
  h += ",est_x,est_y,est_z,est_vx,est_vy,est_vz,est_yaw";
  h += ",step_frequency";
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
  num(r.step_frequency);
  line_ += '\n';
}

}  // namespace leggo::sim
