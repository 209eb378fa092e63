// `leggo view SCENARIO [--seconds S] [--screenshot PNG]`: an interactive
// MuJoCo window (GLFW) with simulated Bruce in real time, driven from the
// keyboard, with MuJoCo simulate's mouse camera, pause, single step, slow
// motion, reset and Ctrl-drag to push the body; overlays of contacts, foot
// paths, the support polygon and the legs' workspaces; a HUD with the
// commanded, limited and walked twist, the heading, the controller's state,
// its contact detector's and state estimator's view (view_controls.hpp has
// the keys). With --seconds it closes by itself, and --screenshot saves the
// last frame (the tests run it under Xvfb and send it keys).
#include <GLFW/glfw3.h>
#include <lodepng.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "default_paths.hpp"
#include "exit_codes.hpp"
#include "simulated_robot.hpp"
#include "mode_option.hpp"
#include "view_controls.hpp"
#include "view_overlay.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/experiment/follow_camera.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/model/math.hpp"

namespace leggo::app {
namespace {

struct ViewOptions {
  std::string scenario;
  double seconds = 0.0;
  std::string screenshot;
  std::string mode;  // empty: the scenario's or controller file's
};

// What the window's callbacks reach through glfwGetWindowUserPointer.
struct ViewWindow {
  ViewControls controls;
  const mjModel* model = nullptr;
  mjvScene* scene = nullptr;
  mjvCamera* camera = nullptr;
  Eigen::Vector3d push = Eigen::Vector3d::Zero();  ///< N, world: the Ctrl-drag's force on the body
};

ViewWindow& windowOf(GLFWwindow* w) { return *static_cast<ViewWindow*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) windowOf(window).controls.key(key);
}

void onButton(GLFWwindow* window, int button, int action, int mods) {
  ViewWindow& v = windowOf(window);
  ViewControls& c = v.controls;
  const bool down = action == GLFW_PRESS;
  // Where the cursor was when the button went down is the last motion event
  // before it (onCursor keeps it), not where it is now: a slow frame may
  // handle the press after the drag has gone on.
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    c.left = down;
    c.pushing = down && (mods & GLFW_MOD_CONTROL) != 0;
    c.press_x = c.last_x;
    c.press_y = c.last_y;
    if (!down) v.push.setZero();
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) c.right = down;
}

// The drag from where it began, as a horizontal force: screen right is the
// camera's right, screen up its forward; 0.5 N per pixel, at most 150 N (a
// firm shove on a 50 kg robot: 300 N for 3 s slid it 12 m).
Eigen::Vector3d pushForce(const ViewControls& c, const mjvCamera& camera) {
  const double az = model::radians(camera.azimuth);
  const Eigen::Vector3d forward(std::cos(az), std::sin(az), 0.0), right(std::sin(az), -std::cos(az), 0.0);
  Eigen::Vector3d f = 0.5 * ((c.last_x - c.press_x) * right - (c.last_y - c.press_y) * forward);
  if (f.norm() > 150.0) f *= 150.0 / f.norm();
  return f;
}

void onCursor(GLFWwindow* window, double x, double y) {
  ViewWindow& v = windowOf(window);
  ViewControls& c = v.controls;
  const double dx = x - c.last_x, dy = y - c.last_y;
  c.last_x = x;
  c.last_y = y;
  if (c.pushing) {
    v.push = pushForce(c, *v.camera);
    return;
  }
  if (!c.left && !c.right) return;
  int w = 0, h = 0;
  glfwGetWindowSize(window, &w, &h);
  const int action = c.left ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_V;  // as MuJoCo's simulate
  if (c.right && v.camera->type == mjCAMERA_TRACKING) {
    // Panning moves the point looked at, which a tracking camera would reset each frame.
    v.camera->type = mjCAMERA_FREE;
    c.camera = ViewCamera::Free;
  }
  mjv_moveCamera(v.model, action, dx / h, dy / h, v.scene, v.camera);
}

void onScroll(GLFWwindow* window, double, double dy) {
  ViewWindow& v = windowOf(window);
  mjv_moveCamera(v.model, mjMOUSE_ZOOM, 0.0, -0.05 * dy, v.scene, v.camera);
}

void applyCamera(ViewCamera mode, const sim::Simulator& sim, mjvCamera& camera) {
  switch (mode) {
    case ViewCamera::Follow: experiment::setFollowCamera(sim.model(), camera); break;
    case ViewCamera::Chase: experiment::setChaseCamera(sim.model(), camera); break;
    case ViewCamera::Free: {
      const sim::GroundTruth g = sim.truth();
      camera.type = mjCAMERA_FREE;  // where the view is now, no longer following
      for (int k = 0; k < 3; ++k) camera.lookat[k] = g.position[k];
      break;
    }
  }
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// The HUD: two columns, names and values.
void hud(const SimulatedRobot& live, const ViewWindow& v, std::string& names, std::string& values) {
  const sim::Simulator& sim = live.simulated();
  const control::Controller& ctl = live.controller();
  const ViewControls& c = v.controls;
  const trajectory::Twist& limited = ctl.locomotionOutput().applied;
  const control::BodyEstimate& e = live.estimate();
  const sim::GroundTruth g = sim.truth();
  const Eigen::Vector3d walked = e.orientation.inverse() * e.velocity;
  const Eigen::Vector3d truly = g.orientation.inverse() * g.linear_velocity;
  char buf[768];
  std::string contacts;
  for (int i = 0; i < model::kNumLegs; ++i) {
    contacts += model::kLegNames[static_cast<std::size_t>(i)];
    contacts += ctl.contacts()[static_cast<std::size_t>(i)].contact ? " down  " : " up    ";
  }
  std::snprintf(buf, sizeof buf,
                "%s, %s controller\n%.2f s%s, speed x%.3g\n%s\n"
                "vx %.2f  vy %.2f  wz %.2f\nvx %.2f  vy %.2f  wz %.2f\nvx %.2f  vy %.2f  wz %.2f\n"
                "vx %.2f  vy %.2f  wz %.2f\n%.1f deg (truth %.1f)\n%s\n%.3f m from the truth\n%.0f N",
                runtime::toString(live.machine().state()), control::toString(live.mode()), sim.time(),
                c.paused ? "  PAUSED" : "", c.speed, toString(c.camera), c.twist.vx, c.twist.vy, c.twist.wz, limited.vx,
                limited.vy, limited.wz, walked.x(), walked.y(), e.angular_velocity.z(), truly.x(), truly.y(),
                g.angular_velocity.z(), model::degrees(yawOf(e.orientation)), model::degrees(yawOf(g.orientation)),
                contacts.c_str(), (e.position - g.position).norm(), v.push.norm());
  values = buf;
  names = "state\ntime\ncamera\ncommand (keys)\nlimited (walked by the engine)\nwalked (state estimate)\n"
          "walked (truth)\nheading (estimate)\ncontacts (detector)\nposition estimate\npush (Ctrl-drag)";
}

constexpr const char* kHelpNames =
    "arrows\na / d\nspace\np / .\n[ / ]\nbackspace\nc\nmouse\nCtrl-drag\nf t s w\nh / Esc";
constexpr const char* kHelpValues =
    "forward, back, turn\nsideways\nstop\npause / one tick\nslower / faster\nreset\ncamera: follow, chase, free\n"
    "left orbit, right pan, scroll zoom\npush the body\ncontacts, foot paths, support, workspaces\nhelp / quit";

struct Gl {
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  void make(const mjModel* m) {
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    mjv_makeScene(m, &scene, 12000);
    mjr_makeContext(m, &context, mjFONTSCALE_100);
  }
  void free() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
};

// The last frame's pixels (bottom row first, as OpenGL reads them) as a PNG.
bool writeScreenshot(GLFWwindow* window, const std::vector<unsigned char>& rgb, const std::string& file) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  std::vector<unsigned char> flipped(rgb.size());
  const std::size_t row = static_cast<std::size_t>(3 * w);
  for (int y = 0; y < h; ++y)
    std::copy_n(rgb.data() + static_cast<std::size_t>(h - 1 - y) * row, row, flipped.data() + static_cast<std::size_t>(y) * row);
  if (lodepng::encode(file, flipped, static_cast<unsigned>(w), static_cast<unsigned>(h), LCT_RGB) != 0) {
    std::cerr << "leggo view: cannot write " << file << "\n";
    return false;
  }
  return true;
}

// The window, 1280 x 720, or nullptr (said why).
GLFWwindow* openWindow() {
  if (glfwInit() != GLFW_TRUE) {
    std::cerr << "leggo view: cannot open a window (no display? try xvfb-run)\n";
    return nullptr;
  }
  GLFWwindow* window = glfwCreateWindow(1280, 720, "leggo view — h: help", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    std::cerr << "leggo view: cannot create an OpenGL window\n";
  }
  return window;
}

// The window's title names the robot's state, for the user and for scripts
// that wait for it to stand before they drive it (tests/cli/view_session.sh).
void showState(GLFWwindow* window, runtime::RobotState state) {
  const std::string title = std::string("leggo view — ") + runtime::toString(state) + " — h: help";
  glfwSetWindowTitle(window, title.c_str());
}

// For scripts (and the tests, which send keys): where it ended.
void printViewSummary(const SimulatedRobot& live, const ViewControls& c, double largest_push) {
  const sim::GroundTruth end = live.simulated().truth();
  std::printf("leggo view: %.2f s simulated, state %s, body at x %.2f m y %.2f m, command vx %.2f vy %.2f wz %.2f "
              "(limits %.2f m/s, %.2f rad/s)%s, speed x%.3g, camera %s, largest push %.0f N\n",
              live.simulated().time(), runtime::toString(live.machine().state()), end.position.x(),
              end.position.y(), c.twist.vx, c.twist.vy, c.twist.wz, c.max_linear, c.max_yaw, c.paused ? ", paused" : "",
              c.speed, toString(c.camera), largest_push);
}

// One frame: the scene, the overlay, the HUD and the help; its pixels into
// `rgb` when a screenshot is wanted.
void drawFrame(GLFWwindow* window, Gl& gl, SimulatedRobot& live, const ViewOverlay& overlay, const ViewWindow& v,
               std::vector<unsigned char>* rgb) {
  const ViewControls& c = v.controls;
  sim::Simulator& sim = live.simulated();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  const mjrRect viewport = {0, 0, w, h};
  gl.option.flags[mjVIS_CONTACTPOINT] = c.contacts;
  gl.option.flags[mjVIS_CONTACTFORCE] = c.contacts;
  mjv_updateScene(sim.model(), sim.data(), &gl.option, nullptr, &gl.camera, mjCAT_ALL, &gl.scene);
  overlay.draw(live, c, v.push, gl.scene);
  mjr_render(viewport, &gl.scene, &gl.context);
  std::string names, values;
  hud(live, v, names, values);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, names.c_str(), values.c_str(), &gl.context);
  if (c.help) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, viewport, kHelpNames, kHelpValues, &gl.context);
  } else {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, viewport, "h: help", nullptr, &gl.context);
  }
  if (rgb != nullptr) {
    rgb->resize(static_cast<std::size_t>(3 * w * h));
    mjr_readPixels(rgb->data(), nullptr, viewport, &gl.context);
  }
}

int view(const ViewOptions& o) {
  experiment::Scenario scenario = experiment::loadScenario(inputFile(o.scenario));
  applyMode(o.mode, scenario);
  auto live = std::make_unique<SimulatedRobot>(scenario);

  GLFWwindow* window = openWindow();
  if (window == nullptr) return 1;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  ViewWindow v;
  v.controls.max_linear = live->runtimeSettings().command.max_linear;
  v.controls.max_yaw = live->runtimeSettings().command.max_angular;
  glfwSetWindowUserPointer(window, &v);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwGetCursorPos(window, &v.controls.last_x, &v.controls.last_y);

  Gl gl;
  gl.make(live->simulated().model());
  applyCamera(ViewCamera::Follow, live->simulated(), gl.camera);
  v.model = live->simulated().model();
  v.scene = &gl.scene;
  v.camera = &gl.camera;
  auto overlay = std::make_unique<ViewOverlay>(*live);

  const auto start = std::chrono::steady_clock::now();
  double last_wall = 0.0, target = 0.0;  // simulated time to reach
  double largest_push = 0.0;             // N, for the summary
  std::vector<unsigned char> rgb;
  runtime::RobotState shown = live->machine().state();
  showState(window, shown);
  while (glfwWindowShouldClose(window) == 0 && !v.controls.quit) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.seconds > 0 && wall >= o.seconds) break;
    ViewControls& c = v.controls;
    if (c.reset) {  // a new run of the scenario: robot, controller and simulator from the start
      c.reset = false;
      gl.free();
      live = std::make_unique<SimulatedRobot>(scenario);
      gl.make(live->simulated().model());
      applyCamera(c.camera == ViewCamera::Free ? ViewCamera::Follow : c.camera, live->simulated(), gl.camera);
      v.model = live->simulated().model();
      overlay = std::make_unique<ViewOverlay>(*live);
      target = 0.0;
      v.push.setZero();
    }
    if (c.camera_changed) {
      c.camera_changed = false;
      applyCamera(c.camera, live->simulated(), gl.camera);
    }
    sim::Simulator& sim = live->simulated();
    // Simulate up to the (scaled) wall clock, one control tick at a time.
    if (!c.paused) target += (wall - last_wall) * c.speed;
    last_wall = wall;
    if (c.paused && c.steps > 0) {
      target = sim.time() + 0.5 * live->period();
      --c.steps;
    }
    if (target > sim.time() + 0.25) target = sim.time() + 0.25;  // a stalled window does not make a burst
    sim.setBodyForce(v.push);
    largest_push = std::max(largest_push, v.push.norm());
    while (sim.time() < target) {
      live->tick(c.twist);
      overlay->record(sim);
    }
    if (live->machine().state() != shown) showState(window, shown = live->machine().state());
    drawFrame(window, gl, *live, *overlay, v, o.screenshot.empty() ? nullptr : &rgb);
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  printViewSummary(*live, v.controls, largest_push);
  int status = kExitOk;
  if (!o.screenshot.empty() && !rgb.empty() && !writeScreenshot(window, rgb, o.screenshot)) status = 1;
  gl.free();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

Runner addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "interactive window: drive simulated Bruce with the keyboard (h: help)");
  cmd->add_option("scenario", o->scenario, "scenario YAML (robot, terrain, gait)")->required();
  cmd->add_option("--seconds", o->seconds, "close after this many seconds (default: on Esc)")->check(finiteIn(0.0, 1e6));
  cmd->add_option("--screenshot", o->screenshot, "save the last frame as PNG");
  addModeOption(cmd, o->mode);
  return [o]() { return view(*o); };
}

}  // namespace leggo::app
