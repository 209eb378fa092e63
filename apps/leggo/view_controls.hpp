#pragma once
// What the keyboard and mouse of `leggo view` have asked for — the driving
// twist (clamped to the serve limits: config/controller.yaml, runtime), the
// simulation's pace (pause, single step, slow motion, reset), the camera,
// the overlays and a push on the body. Plain state and the key mapping; the
// window's callbacks (view_command.cpp) feed it.

#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>

#include "leggo/trajectory/tip_state.hpp"

namespace leggo::app {

enum class ViewCamera { Follow, Chase, Free };
inline const char* toString(ViewCamera c) {
  return c == ViewCamera::Follow ? "follow" : c == ViewCamera::Chase ? "chase (behind, low: tunnels)" : "free";
}

struct ViewControls {
  // Driving: arrows ±0.1 m/s forward and ±0.1 rad/s yaw, a/d ±0.05 m/s sideways, space stops.
  trajectory::Twist twist;
  double max_linear = 0.0;  ///< m/s, |vx| and |vy| (runtime.max_linear_speed)
  double max_yaw = 0.0;     ///< rad/s (runtime.max_yaw_rate)
  // Pace: p pauses, . steps one control tick while paused, [ and ] halve and
  // double the speed (1/16 to 1), backspace resets the run.
  bool paused = false;
  int steps = 0;  ///< single steps asked for while paused
  double speed = 1.0;
  bool reset = false;
  bool quit = false;
  // View: c cycles the camera; f contact points and forces, t foot paths,
  // s the support polygon, w the legs' workspaces; h the help.
  ViewCamera camera = ViewCamera::Follow;
  bool camera_changed = false;
  bool contacts = false, paths = true, support = true, workspaces = false, help = false;
  // Mouse: left drag orbits, right drag pans, scroll zooms; Ctrl + left
  // drag pushes the body (the drag's length and direction on the screen).
  bool left = false, right = false, pushing = false;
  double last_x = 0, last_y = 0, press_x = 0, press_y = 0;

  void clampTwist() {
    const auto round = [](double v) { return std::round(v * 1000.0) / 1000.0; };  // keys add 0.1s: no 0.30000004
    twist.vx = std::clamp(round(twist.vx), -max_linear, max_linear);
    twist.vy = std::clamp(round(twist.vy), -max_linear, max_linear);
    twist.wz = std::clamp(round(twist.wz), -max_yaw, max_yaw);
  }

  /// A key pressed (or repeating), as GLFW names it.
  void key(int k) {
    switch (k) {
      case GLFW_KEY_UP: twist.vx += 0.1; break;
      case GLFW_KEY_DOWN: twist.vx -= 0.1; break;
      case GLFW_KEY_LEFT: twist.wz += 0.1; break;
      case GLFW_KEY_RIGHT: twist.wz -= 0.1; break;
      case GLFW_KEY_A: twist.vy += 0.05; break;
      case GLFW_KEY_D: twist.vy -= 0.05; break;
      case GLFW_KEY_SPACE: twist = {}; break;
      case GLFW_KEY_P: paused = !paused; break;
      case GLFW_KEY_PERIOD: if (paused) ++steps; break;
      case GLFW_KEY_LEFT_BRACKET: speed = std::max(1.0 / 16.0, 0.5 * speed); break;
      case GLFW_KEY_RIGHT_BRACKET: speed = std::min(1.0, 2.0 * speed); break;
      case GLFW_KEY_BACKSPACE: reset = true; break;
      case GLFW_KEY_C:
        camera = camera == ViewCamera::Follow ? ViewCamera::Chase
                 : camera == ViewCamera::Chase ? ViewCamera::Free : ViewCamera::Follow;
        camera_changed = true;
        break;
      case GLFW_KEY_F: contacts = !contacts; break;
      case GLFW_KEY_T: paths = !paths; break;
      case GLFW_KEY_S: support = !support; break;
      case GLFW_KEY_W: workspaces = !workspaces; break;
      case GLFW_KEY_H: help = !help; break;
      case GLFW_KEY_ESCAPE: quit = true; break;
      default: return;
    }
    clampTwist();
  }
};

}  // namespace leggo::app
