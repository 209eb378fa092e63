#pragma once
// The one view of the robot that the video and the interactive viewer share:
// a camera tracking the body from behind and to the left, slightly above.

#include <mujoco/mujoco.h>

namespace leggo::sim {

inline void setFollowCamera(const mjModel* model, mjvCamera& camera) {
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_TRACKING;
  camera.trackbodyid = mj_name2id(model, mjOBJ_BODY, "body");
  camera.distance = 3.2;    // m
  camera.azimuth = 135.0;   // deg
  camera.elevation = -22.0; // deg
}

}  // namespace leggo::sim
