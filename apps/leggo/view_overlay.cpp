#include "view_overlay.hpp"

#include <string>
#include <vector>

#include "leggo/model/convex_hull.hpp"

namespace leggo::app {
namespace {

void addConnector(mjvScene& scene, int type, double width, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  g->category = mjCAT_DECOR;
}

void addBox(mjvScene& scene, const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Matrix3d& rot,
            const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjtNum size[3] = {half.x(), half.y(), half.z()};
  mjtNum pos[3] = {centre.x(), centre.y(), centre.z()};
  mjtNum mat[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = rot(r, c);
  mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba);
  g->category = mjCAT_DECOR;
}

void addSphere(mjvScene& scene, const Eigen::Vector3d& at, double radius, const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjtNum size[3] = {radius, radius, radius};
  mjtNum pos[3] = {at.x(), at.y(), at.z()};
  mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
}

}  // namespace

ViewOverlay::ViewOverlay(const SimulatedRobot& live) {
  const mjModel* m = live.simulated().model();
  for (int i = 0; i < model::kNumLegs; ++i) {
    const std::string site = std::string(model::kLegNames[static_cast<std::size_t>(i)]) + "_tip";
    tip_site_[static_cast<std::size_t>(i)] = mj_name2id(m, mjOBJ_SITE, site.c_str());
  }
}

void ViewOverlay::record(const sim::Simulator& sim) {
  if (tick_++ % 8 != 0) return;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const int s = tip_site_[static_cast<std::size_t>(i)];
    if (s < 0) continue;
    const mjtNum* p = sim.data()->site_xpos + 3 * s;
    path_[static_cast<std::size_t>(i)][static_cast<std::size_t>(head_)] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  head_ = (head_ + 1) % kPathLength;
  if (count_ < kPathLength) ++count_;
}

void ViewOverlay::draw(const SimulatedRobot& live, const ViewControls& controls, const Eigen::Vector3d& push,
                       mjvScene& scene) const {
  const sim::Simulator& sim = live.simulated();
  const sim::GroundTruth truth = sim.truth();
  const Eigen::Matrix3d body_rot = truth.orientation.toRotationMatrix();
  const double ground = sim.groundHeight(truth.position.x(), truth.position.y());
  if (controls.paths) {
    static constexpr float kPath[4] = {0.95f, 0.75f, 0.1f, 0.9f};
    for (std::size_t i = 0; i < path_.size(); ++i) {
      for (int k = 1; k < count_; ++k) {  // from the newest sample back to the oldest
        const int a = (head_ - k + kPathLength) % kPathLength, b = (head_ - k - 1 + kPathLength) % kPathLength;
        addConnector(scene, mjGEOM_LINE, 2.0, path_[i][static_cast<std::size_t>(a)], path_[i][static_cast<std::size_t>(b)],
                     kPath);
      }
    }
  }
  if (controls.support) {
    // The feet the contact detector says are down (the controller's view), at MuJoCo's tip positions.
    std::vector<Eigen::Vector2d> down;
    double z = 0.0;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const int s = tip_site_[static_cast<std::size_t>(i)];
      if (s < 0 || !live.controller().contacts()[static_cast<std::size_t>(i)].contact) continue;
      const mjtNum* p = sim.data()->site_xpos + 3 * s;
      down.emplace_back(p[0], p[1]);
      z += p[2];
    }
    if (down.size() >= 3) {
      z /= static_cast<double>(down.size());
      const std::vector<Eigen::Vector2d> hull = model::convexHull(down);
      static constexpr float kEdge[4] = {0.1f, 0.85f, 0.3f, 1.0f};
      for (std::size_t k = 0; k < hull.size(); ++k) {
        const Eigen::Vector2d& a = hull[k];
        const Eigen::Vector2d& b = hull[(k + 1) % hull.size()];
        addConnector(scene, mjGEOM_CAPSULE, 0.006, {a.x(), a.y(), z}, {b.x(), b.y(), z}, kEdge);
      }
    }
    static constexpr float kCom[4] = {0.9f, 0.1f, 0.1f, 1.0f};
    addSphere(scene, {truth.com.x(), truth.com.y(), z == 0.0 ? ground : z}, 0.02, kCom);
  }
  if (controls.workspaces) {
    // Each leg's usable box on the ground under its nominal foothold (body frame), tilted with the body.
    const model::Capability& cap = live.controller().locomotionModel().capability();
    const double stance = live.controller().locomotionModel().stanceHeight();
    static constexpr float kBox[4] = {0.3f, 0.6f, 1.0f, 0.25f};
    for (int i = 0; i < model::kNumLegs; ++i) {
      const auto& ws = cap.workspace[static_cast<std::size_t>(i)];
      const Eigen::Vector3d foot = live.robot().legs[static_cast<std::size_t>(i)].nominal_foothold;
      const double half_y = 0.5 * ws.lateralLength();
      const Eigen::Vector3d centre_body(0.5 * (ws.x_min + ws.x_max), foot.y(), -stance);
      const Eigen::Vector3d half(0.5 * ws.length(), half_y, 0.004);
      addBox(scene, truth.position + body_rot * centre_body, half, body_rot, kBox);
    }
  }
  if (push.norm() > 0.0) {
    static constexpr float kPush[4] = {1.0f, 0.2f, 0.8f, 1.0f};
    addConnector(scene, mjGEOM_ARROW, 0.02, truth.position, truth.position + 0.004 * push, kPush);  // 100 N: 0.4 m
  }
}

}  // namespace leggo::app
