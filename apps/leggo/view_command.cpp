// `leggo view SCENARIO [--seconds S] [--screenshot PNG]`: an interactive
// MuJoCo window (GLFW) with simulated Bruce in real time. Arrow keys drive
// (up/down 0.1 m/s, left/right 0.1 rad/s), a/d step sideways, space stops,
// Esc quits. With --seconds it closes by itself, and --screenshot saves the
// last frame (the test runs it under Xvfb).
#include <GLFW/glfw3.h>
#include <lodepng.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "mode_option.hpp"
#include "live_robot.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/sim/follow_camera.hpp"
#include "leggo/sim/scenario.hpp"

namespace leggo::app {
namespace {

struct ViewOptions {
  std::string scenario;
  double seconds = 0.0;
  std::string screenshot;
  std::string mode;  // empty: the scenario's or controller file's
};

struct Keys {
  trajectory::Twist twist;
  bool quit = false;
};

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* keys = static_cast<Keys*>(glfwGetWindowUserPointer(window));
  switch (key) {
    case GLFW_KEY_UP: keys->twist.vx += 0.1; break;
    case GLFW_KEY_DOWN: keys->twist.vx -= 0.1; break;
    case GLFW_KEY_LEFT: keys->twist.wz += 0.1; break;
    case GLFW_KEY_RIGHT: keys->twist.wz -= 0.1; break;
    case GLFW_KEY_A: keys->twist.vy += 0.05; break;
    case GLFW_KEY_D: keys->twist.vy -= 0.05; break;
    case GLFW_KEY_SPACE: keys->twist = {}; break;
    case GLFW_KEY_ESCAPE: keys->quit = true; break;
    default: break;
  }
}

int view(const ViewOptions& o) {
  std::unique_ptr<LiveRobot> live;
  try {
    sim::Scenario scenario = sim::loadScenario(o.scenario);
    applyMode(o.mode, scenario);
    live = std::make_unique<LiveRobot>(scenario);
  } catch (const config::ConfigError& e) {
    std::cerr << "leggo view: " << e.what() << "\n";
    return kExitBadInput;
  }
  sim::Simulator& sim = *live->simulator();

  if (glfwInit() != GLFW_TRUE) {
    std::cerr << "leggo view: cannot open a window (no display? try xvfb-run)\n";
    return 1;
  }
  const int width = 1024, height = 640;
  GLFWwindow* window = glfwCreateWindow(width, height, "leggo view — arrows drive, space stops, Esc quits", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    std::cerr << "leggo view: cannot create an OpenGL window\n";
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  Keys keys;
  glfwSetWindowUserPointer(window, &keys);
  glfwSetKeyCallback(window, onKey);

  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  mjv_defaultScene(&scene);
  mjv_defaultCamera(&camera);
  mjv_defaultOption(&option);
  mjr_defaultContext(&context);
  mjv_makeScene(sim.model(), &scene, 4000);
  mjr_makeContext(sim.model(), &context, mjFONTSCALE_150);
  sim::setFollowCamera(sim.model(), camera);

  const auto start = std::chrono::steady_clock::now();
  std::vector<unsigned char> rgb;
  while (glfwWindowShouldClose(window) == 0 && !keys.quit) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.seconds > 0 && wall >= o.seconds) break;
    // Simulate up to the wall clock, one control tick at a time.
    while (sim.time() < wall) live->tick(keys.twist);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    const mjrRect viewport = {0, 0, w, h};
    mjv_updateScene(sim.model(), sim.data(), &option, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(viewport, &scene, &context);
    char status[160];
    std::snprintf(status, sizeof status, "%s  t %.1f s  vx %.2f  vy %.2f  wz %.2f", runtime::toString(live->machine().state()),
                  sim.time(), keys.twist.vx, keys.twist.vy, keys.twist.wz);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, status, nullptr, &context);
    if (!o.screenshot.empty()) {
      rgb.resize(static_cast<std::size_t>(3 * w * h));
      mjr_readPixels(rgb.data(), nullptr, viewport, &context);
    }
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  int status = kExitOk;
  if (!o.screenshot.empty() && !rgb.empty()) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    std::vector<unsigned char> flipped(rgb.size());
    const std::size_t row = static_cast<std::size_t>(3 * w);
    for (int y = 0; y < h; ++y)
      std::copy_n(rgb.data() + static_cast<std::size_t>(h - 1 - y) * row, row, flipped.data() + static_cast<std::size_t>(y) * row);
    if (lodepng::encode(o.screenshot, flipped, static_cast<unsigned>(w), static_cast<unsigned>(h), LCT_RGB) != 0) {
      std::cerr << "leggo view: cannot write " << o.screenshot << "\n";
      status = 1;
    }
  }
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

Runner addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "interactive window: drive simulated Bruce with the arrow keys");
  cmd->add_option("scenario", o->scenario, "scenario YAML (robot, terrain, gait)")->required();
  cmd->add_option("--seconds", o->seconds, "close after this many seconds (default: on Esc)")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--screenshot", o->screenshot, "save the last frame as PNG");
  addModeOption(cmd, o->mode);
  return [o]() { return view(*o); };
}

}  // namespace leggo::app
