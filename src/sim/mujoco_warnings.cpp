#include "leggo/sim/mujoco_warnings.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

namespace leggo::sim {
namespace {

constexpr long kPrinted = 3;  // the first few go to stderr; the rest are counted

std::mutex& lock() {
  static std::mutex m;
  return m;
}

MujocoWarnings& state() {
  static MujocoWarnings w;
  return w;
}

void onWarning(const char* message) {
  const std::lock_guard<std::mutex> guard(lock());
  MujocoWarnings& w = state();
  if (w.count == 0) w.first = message;
  ++w.count;
  if (w.count <= kPrinted) std::fprintf(stderr, "leggo: MuJoCo warning: %s\n", message);
  if (w.count == kPrinted + 1) std::fprintf(stderr, "leggo: further MuJoCo warnings are counted in metrics.json\n");
}

}  // namespace

void captureMujocoWarnings() { mju_user_warning = onWarning; }

MujocoWarnings mujocoWarnings() {
  const std::lock_guard<std::mutex> guard(lock());
  return state();
}

void resetMujocoWarnings() {
  const std::lock_guard<std::mutex> guard(lock());
  state() = MujocoWarnings{};
}

}  // namespace leggo::sim
