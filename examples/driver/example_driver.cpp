// A drive driver for leggo, as a robot's team would write one: the template
// of docs/guide/hardware-driver.md. Every control period (800 Hz) it
//   1. reads the drives and the IMU          (here: FakeDrives, replace it)
//   2. publishes them as a StateMessage       (in place, in shared memory)
//   3. waits up to half a period for the controller's CommandMessage
//   4. writes torques to the drives — or, when the controller has gone quiet
//      for the watchdog's timeout or asks for it, damps the joints.
// It needs only leggo's hardware library and headers (leggo_hardware), and
// iceoryx's RouDi running. Build: part of leggo's build (target
// leggo-example-driver). Run: `iox-roudi &`, this, then
// `leggo serve --sim SCENARIO --plant shm`.
//
// Usage: leggo-example-driver [--link NAME] [--duration SECONDS]
#include <time.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "leggo/hardware/drive_watchdog.hpp"
#include "leggo/hardware/shm_link.hpp"

namespace {

using namespace leggo::hardware;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }

// Stand-in for the real drives: each joint a small inertia with friction,
// driven by the torque it is given. Replace read()/write() with your
// EtherCAT PDO exchange or CAN frames; keep them free of allocation.
class FakeDrives {
 public:
  void read(double* q, double* qd, double* tau) const {
    for (int j = 0; j < kWireJoints; ++j) {
      q[j] = q_[j];
      qd[j] = qd_[j];
      tau[j] = tau_[j];  // a real SEA drive reports its spring's torque
    }
  }
  void write(const double* tau, double dt) {
    constexpr double inertia = 0.05;  // kg·m²
    constexpr double friction = 2.0;  // N·m·s/rad
    for (int j = 0; j < kWireJoints; ++j) {
      tau_[j] = tau[j];
      qd_[j] += dt * (tau[j] - friction * qd_[j]) / inertia;
      q_[j] += dt * qd_[j];
    }
  }

 private:
  double q_[kWireJoints] = {}, qd_[kWireJoints] = {}, tau_[kWireJoints] = {};
};

std::int64_t addNs(timespec& t, std::int64_t ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1'000'000'000) {
    t.tv_nsec -= 1'000'000'000;
    ++t.tv_sec;
  }
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  std::string link_name = defaultLinkName();
  double duration = 0.0;  // 0: until Ctrl-C
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--link") == 0 && i + 1 < argc) {
      link_name = argv[++i];
    } else if (std::strcmp(argv[i], "--duration") == 0 && i + 1 < argc) {
      duration = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--link NAME] [--duration SECONDS]\n", argv[0]);
      return 2;
    }
  }
  constexpr double kRate = 800.0;             // Hz: the bus cycle, as leggo's control_rate
  constexpr double kCommandTimeout = 0.010;   // s: the drives' watchdog (leggo's sim-driver uses the same)
  constexpr double kDamping = 5.0;            // N·m·s/rad: when it trips, or the controller asks to damp
  const std::int64_t period_ns = static_cast<std::int64_t>(1e9 / kRate);

  std::unique_ptr<DriverLink> link;
  try {
    joinSharedMemory("leggo-example-driver");
    link = std::make_unique<DriverLink>(link_name);
  } catch (const LinkError& e) {
    std::fprintf(stderr, "leggo-example-driver: %s\n", e.what());
    return 4;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  FakeDrives drives;
  DriveWatchdog watchdog(kCommandTimeout, kDamping);
  double tau[kWireJoints] = {};
  double qd_now[kWireJoints] = {};
  std::uint64_t periods = 0, answered = 0;
  const std::int64_t start_ns = monotonicNanoseconds();
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  std::printf("leggo-example-driver: link '%s', %.0f Hz\n", link_name.c_str(), kRate);
  std::fflush(stdout);
  while (!g_stop && (duration <= 0.0 || periods < static_cast<std::uint64_t>(duration * kRate))) {
    // 1–2. Read the drives into a message loaned from shared memory; publish it.
    std::uint64_t sent = 0;
    if (StateMessage* m = link->loanState()) {
      drives.read(m->q, m->qd, m->tau);
      for (int j = 0; j < kWireJoints; ++j) qd_now[j] = m->qd[j];
      m->time = 1e-9 * static_cast<double>(monotonicNanoseconds() - start_ns);
      m->flags = 0;  // no IMU here; a real driver fills imu_* and sets kStateImuValid
      sent = link->publishState();
    }
    // 3. The command answering it, for up to half a period.
    const std::int64_t deadline = monotonicNanoseconds() + period_ns / 2;
    for (std::int64_t now = monotonicNanoseconds(); now < deadline; now = monotonicNanoseconds()) {
      const CommandMessage* c = link->waitCommand(1e-9 * static_cast<double>(deadline - now));
      if (c == nullptr) continue;
      watchdog.commanded(monotonicNanoseconds());
      for (int j = 0; j < kWireJoints; ++j) tau[j] = c->tau[j];
      if (c->mode == CommandMode::Damp) watchdog.damp(qd_now, tau, kWireJoints);
      if (c->answers == sent) {
        ++answered;
        break;
      }
    }
    // 4. The drive-side watchdog: a silent controller gets damped joints, not its last torque.
    if (watchdog.mustDamp(monotonicNanoseconds())) watchdog.damp(qd_now, tau, kWireJoints);
    drives.write(tau, 1.0 / kRate);
    ++periods;
    const std::int64_t wake = addNs(next, period_ns);
    if (wake > monotonicNanoseconds()) clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  const LinkCounters c = link->counters();
  std::printf("leggo-example-driver: %llu periods, %llu answered in time; %llu commands received (%llu lost); "
              "watchdog tripped %llu times%s\n",
              static_cast<unsigned long long>(periods), static_cast<unsigned long long>(answered),
              static_cast<unsigned long long>(c.received), static_cast<unsigned long long>(c.lost),
              static_cast<unsigned long long>(watchdog.trips()),
              watchdog.mustDamp(monotonicNanoseconds()) ? ", damping at the end" : "");
  // 5. Close the link without hanging on it: a controller killed while it
  //    published can leave a lock of our command port held for ever.
  closeLinkWithin(kLinkCloseGrace, 0, "leggo-example-driver", [&] { link.reset(); });
  return 0;
}
