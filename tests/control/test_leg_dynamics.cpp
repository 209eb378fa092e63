// The controller's inverse dynamics (the recursive Newton–Euler written out
// for the leg) against two independent engines: orocos-KDL's generic solver
// on the description's chain, and MuJoCo's mj_inverse on a fixed-base
// single-leg model written here from the same robot description (KDL's
// solver is held to MuJoCo too, so the reference itself is checked).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>

#include "bruce.hpp"
#include "leggo/control/kdl_leg_dynamics.hpp"
#include "leggo/control/leg_dynamics.hpp"

namespace leggo::control {
namespace {

std::string singleLegMjcf(const model::LegModel& leg) {
  std::ostringstream x;
  x.precision(17);
  auto inertial = [&](const model::LinkInertia& li) {
    x << "<inertial pos='" << li.com.x() << " " << li.com.y() << " " << li.com.z() << "' mass='" << li.mass
      << "' diaginertia='" << li.inertia.x() << " " << li.inertia.y() << " " << li.inertia.z() << "'/>";
  };
  x << "<mujoco model='leg'><compiler angle='radian' autolimits='true'/>"
    << "<option gravity='0 0 -9.81' timestep='0.00125'/><worldbody>"
    << "<body name='coxa' pos='" << leg.pivot.x() << " " << leg.pivot.y() << " " << leg.pivot.z()
    << "' euler='0 0 " << leg.mountYaw() << "'>";
  inertial(leg.inertia[0]);
  x << "<joint name='coxa' type='hinge' axis='0 0 1'/>"
    << "<body name='femur' pos='" << leg.links.coxa << " 0 0'>";
  inertial(leg.inertia[1]);
  x << "<joint name='femur' type='hinge' axis='0 -1 0'/>"
    << "<body name='tibia' pos='" << leg.links.femur << " 0 0'>";
  inertial(leg.inertia[2]);
  x << "<joint name='tibia' type='hinge' axis='0 1 0'/>"
    << "</body></body></body></worldbody></mujoco>";
  return x.str();
}

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, MjModelDeleter> loadFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "leg.xml", static_cast<int>(xml.size()));
  const int i = mj_findFileVFS(vfs.get(), "leg.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("leg.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) ADD_FAILURE() << "MuJoCo: " << error;
  return std::unique_ptr<mjModel, MjModelDeleter>(m);
}

// Both solvers against mj_inverse on random states inside the joint limits.
TEST(LegDynamicsVsMuJoCo, InverseDynamicsAgreesWithMjInverse) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> rate(-8.0, 8.0), accel(-200.0, 200.0);
  int checked = 0;
  double largest = 0.0;
  for (const auto& leg : test::bruce().legs) {
    auto m = loadFromString(singleLegMjcf(leg));
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->nv, 3);
    std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
    const LegDynamics dynamics(leg, Eigen::Vector3d(0, 0, -9.81));
    KdlLegDynamics kdl(leg, Eigen::Vector3d(0, 0, -9.81));
    for (int n = 0; n < 300; ++n) {
      model::JointVector q, qd, qdd, tau, tau_kdl;
      for (int k = 0; k < 3; ++k) {
        const auto& lim = leg.joints[static_cast<std::size_t>(k)];
        q[k] = std::uniform_real_distribution<double>(lim.min, lim.max)(rng);
        qd[k] = rate(rng);
        qdd[k] = accel(rng);
        d->qpos[k] = q[k];
        d->qvel[k] = qd[k];
        d->qacc[k] = qdd[k];
      }
      mj_inverse(m.get(), d.get());
      dynamics.torques(q, qd, qdd, tau);
      ASSERT_TRUE(kdl.torques(q, qd, qdd, tau_kdl));
      for (int k = 0; k < 3; ++k) {
        ASSERT_NEAR(tau[k], d->qfrc_inverse[k], 1e-6) << "joint " << k;
        ASSERT_NEAR(tau_kdl[k], d->qfrc_inverse[k], 1e-6) << "joint " << k << " (KDL)";
        largest = std::max(largest, std::abs(tau[k]));
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 * 300);
  EXPECT_GT(largest, 5.0);  // the states load the joints: a zero torque would not pass
}

// The written-out recursion against KDL's generic one to rounding, with
// gravity along any direction in the body frame (the body tilted) and
// velocities and accelerations beyond the limits a walk reaches, so that
// every Coriolis and centripetal term is large.
TEST(LegDynamicsVsKdl, AgreesToRoundingForAnyGravityAndState) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (const auto& leg : test::bruce().legs) {
    for (int g = 0; g < 5; ++g) {
      const Eigen::Vector3d gravity = 9.81 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      const LegDynamics dynamics(leg, gravity);
      KdlLegDynamics kdl(leg, gravity);
      for (int n = 0; n < 200; ++n) {
        const model::JointVector q(3.2 * unit(rng), 3.2 * unit(rng), 3.2 * unit(rng));
        const model::JointVector qd(20.0 * unit(rng), 20.0 * unit(rng), 20.0 * unit(rng));
        const model::JointVector qdd(500.0 * unit(rng), 500.0 * unit(rng), 500.0 * unit(rng));
        model::JointVector tau, tau_kdl;
        dynamics.torques(q, qd, qdd, tau);
        ASSERT_TRUE(kdl.torques(q, qd, qdd, tau_kdl));
        for (int k = 0; k < 3; ++k) {
          const double scale = std::max(1.0, std::abs(tau_kdl[k]));
          ASSERT_NEAR(tau[k], tau_kdl[k], 1e-12 * scale) << "leg " << static_cast<int>(leg.id) << " joint " << k;
          worst = std::max(worst, std::abs(tau[k] - tau_kdl[k]) / scale);
        }
      }
    }
  }
  std::printf("leg dynamics vs KDL: worst relative difference %.1e\n", worst);
}

TEST(LegDynamicsVsMuJoCo, GravityTermHoldsTheLegStill) {
  // Zero velocity and acceleration: only gravity, and it must be non-trivial.
  const auto& leg = test::bruce().leg(model::LegId::ML);
  const LegDynamics dynamics(leg, Eigen::Vector3d(0, 0, -9.81));
  model::JointVector tau;
  dynamics.torques({0.0, 0.0, M_PI / 2}, model::JointVector::Zero(), model::JointVector::Zero(), tau);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);  // the coxa's axis is vertical
  EXPECT_GT(std::abs(tau[1]), 0.5);  // the femur holds the leg's weight
}

}  // namespace
}  // namespace leggo::control
