// `leggo teleop [--vx V --vy V --wz W --duration S] [--domain N]`: twists on
// cmd_vel at 20 Hz. With no velocity given and a terminal, the keyboard
// drives: arrows forward/back and turn, a/d sideways, space stops, q quits.
// It prints the robot's odometry as it comes back, and each change of the
// robot's diagnostics (a failed leg, a lost IMU, its state).
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "leggo/runtime/dds_bridge.hpp"

namespace leggo::app {
namespace {


struct TeleopOptions {
  std::optional<double> vx, vy, wz;
  double duration = 0.0;
  int domain = 0;
  bool localhost = true;
};

// Raw, non-blocking terminal input for the keyboard mode; restored on exit.
class RawTerminal {
 public:
  RawTerminal() {
    tcgetattr(STDIN_FILENO, &saved_);
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }
  ~RawTerminal() { tcsetattr(STDIN_FILENO, TCSANOW, &saved_); }
  int key() {
    unsigned char c = 0;
    if (read(STDIN_FILENO, &c, 1) != 1) return -1;
    if (c == 27) {  // arrow keys: ESC [ A/B/C/D
      unsigned char seq[2];
      if (read(STDIN_FILENO, seq, 2) == 2 && seq[0] == '[') return 256 + seq[1];
      return 27;
    }
    return c;
  }

 private:
  termios saved_{};
};

// What the robot sent, at the end: its last odometry and diagnostics, and
// what rviz would get (the URDF and the frames).
void printWhatCame(runtime::DdsBridge& bridge, const ros::Odometry& odom) {
  ros::DiagnosticArray health;
  std::printf("leggo teleop: last odometry x %.3f m y %.3f m\n", odom.position.x, odom.position.y);
  if (bridge.latestDiagnostics(health)) {
    int ok = 0;
    for (const ros::DiagnosticStatus& d : health.status) ok += d.level == ros::DiagnosticStatus::kOk;
    std::printf("leggo teleop: diagnostics %d of %zu ok", ok, health.status.size());
    for (const ros::DiagnosticStatus& d : health.status)
      if (d.level != ros::DiagnosticStatus::kOk) std::printf("; %s: %s", d.name.c_str(), d.message.c_str());
    std::printf("\n");
  } else {
    std::printf("leggo teleop: no diagnostics received\n");
  }
  // What rviz would get: the URDF and the frames.
  std::string urdf;
  ros::TFMessage dynamic, fixed;
  if (bridge.robotDescription(urdf)) {
    std::printf("leggo teleop: robot_description %zu bytes of URDF\n", urdf.size());
  } else {
    std::printf("leggo teleop: no robot_description received\n");
  }
  if (bridge.latestTransforms(dynamic, fixed) && !dynamic.transforms.empty()) {
    const ros::TransformStamped& t = dynamic.transforms.front();
    std::printf("leggo teleop: tf %s -> %s at x %.3f m y %.3f m; tf_static %zu frames\n", t.header.frame_id.c_str(),
                t.child_frame_id.c_str(), t.translation.x, t.translation.y, fixed.transforms.size());
  } else {
    std::printf("leggo teleop: no tf and tf_static received\n");
  }
}

int teleop(const TeleopOptions& o) {
  auto bridge = std::make_unique<runtime::DdsBridge>(runtime::BridgeRole::Operator, runtime::DdsOptions{o.domain, o.localhost});
  const bool scripted = o.vx || o.vy || o.wz || isatty(STDIN_FILENO) == 0;
  ros::Twist twist;
  twist.linear.x = o.vx.value_or(0.0);
  twist.linear.y = o.vy.value_or(0.0);
  twist.angular.z = o.wz.value_or(0.0);
  std::unique_ptr<RawTerminal> terminal;
  if (!scripted) {
    terminal = std::make_unique<RawTerminal>();
    std::printf("leggo teleop: arrows drive (0.1 m/s, 0.1 rad/s steps), a/d sideways, space stops, q quits\n");
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  ros::Odometry odom;
  ros::DiagnosticArray health;
  std::map<std::string, std::string> said;  // each status's last message, to print changes only
  auto sayChanges = [&] {
    if (!bridge->latestDiagnostics(health)) return;
    for (const ros::DiagnosticStatus& d : health.status) {
      std::string& last = said[d.name];
      if (last == d.message) continue;
      const bool first = last.empty();
      last = d.message;
      if (first && d.level == ros::DiagnosticStatus::kOk) continue;  // healthy from the start: nothing to say
      std::printf("%st %6.1f s  %s: %s\n", terminal ? "\r" : "", elapsed(), d.name.c_str(), d.message.c_str());
    }
  };
  int tick = 0;
  for (;;) {
    if (o.duration > 0 && elapsed() >= o.duration) break;
    if (terminal) {
      for (int k = terminal->key(); k >= 0; k = terminal->key()) {
        if (k == 'q') return kExitOk;
        if (k == ' ') twist = ros::Twist{};
        if (k == 256 + 'A') twist.linear.x += 0.1;
        if (k == 256 + 'B') twist.linear.x -= 0.1;
        if (k == 256 + 'C') twist.angular.z -= 0.1;
        if (k == 256 + 'D') twist.angular.z += 0.1;
        if (k == 'a') twist.linear.y += 0.05;
        if (k == 'd') twist.linear.y -= 0.05;
      }
    }
    bridge->publish(twist);
    sayChanges();
    if (++tick % 20 == 0 && bridge->latestOdometry(odom)) {
      std::printf("%s t %6.1f s  cmd (%.2f, %.2f, %.2f)  odom x %6.2f m y %6.2f m%s", terminal ? "\r" : "", elapsed(),
                  twist.linear.x, twist.linear.y, twist.angular.z, odom.position.x, odom.position.y,
                  terminal ? "   " : "\n");
      std::fflush(stdout);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!bridge->latestOdometry(odom)) {
    // Commands into the void are a failure a script must see.
    std::fprintf(stderr, "leggo teleop: no odometry received: no robot answered on DDS domain %d\n", o.domain);
    return kExitNoRobot;
  }
  printWhatCame(*bridge, odom);
  return kExitOk;
}

}  // namespace

Runner addTeleopCommand(CLI::App& app) {
  auto o = std::make_shared<TeleopOptions>();
  CLI::App* cmd = app.add_subcommand("teleop", "send twists on cmd_vel (keyboard, or fixed with --vx/--vy/--wz)");
  cmd->add_option("--vx", o->vx, "forward velocity, m/s (scripted mode)")->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--vy", o->vy, "leftward velocity, m/s")->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--wz", o->wz, "yaw rate, rad/s")->check(finiteIn(-10.0, 10.0));
  cmd->add_option("--duration", o->duration, "seconds to run (default: until q)")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--domain", o->domain, "DDS domain id (default: ROS_DOMAIN_ID, as ROS 2 reads it; else 0)")
      ->envname("ROS_DOMAIN_ID")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  cmd->add_flag("!--no-localhost", o->localhost, "allow DDS beyond 127.0.0.1");
  return [o]() { return teleop(*o); };
}

}  // namespace leggo::app
