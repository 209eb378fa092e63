#pragma once
// The one view of the robot that the video and the interactive viewer share:
// a camera tracking the body from behind and to the left, slightly above —
// or, between a tunnel's walls (a model with the geom `tunnel_wall_left`),
// straight behind it and below the walls' top, so that the robot and not a
// wall fills the picture.

#include <mujoco/mujoco.h>

namespace leggo::experiment {

inline bool hasTunnel(const mjModel* model) { return mj_name2id(model, mjOBJ_GEOM, "tunnel_wall_left") >= 0; }

/// The chase view inside a tunnel: 2 m behind, 25° down, so the camera sits
/// 0.85 m above the body (about 1.3 m: under a 1.5 m wall), on its centre line.
inline void setChaseCamera(const mjModel* model, mjvCamera& camera) {
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_TRACKING;
  camera.trackbodyid = mj_name2id(model, mjOBJ_BODY, "body");
  camera.distance = 2.0;    // m
  camera.azimuth = 0.0;     // deg: looking along +x, the walking direction
  camera.elevation = -25.0; // deg
}

inline void setFollowCamera(const mjModel* model, mjvCamera& camera) {
  if (hasTunnel(model)) {
    setChaseCamera(model, camera);
    return;
  }
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_TRACKING;
  camera.trackbodyid = mj_name2id(model, mjOBJ_BODY, "body");
  camera.distance = 3.2;    // m
  camera.azimuth = 135.0;   // deg
  camera.elevation = -22.0; // deg
}

}  // namespace leggo::experiment
