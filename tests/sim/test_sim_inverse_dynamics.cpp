// The controller's inverse dynamics (its recursive Newton–Euler, per leg) against MuJoCo's
// mj_inverse on the simulator's own model — the MJCF leggo builds for runs,
// with its armature and linkage damping — rather than on a hand-written
// single-leg model. The robot hangs in the air with its base at rest and not
// accelerating, so each leg's joint torques are that leg's fixed-base
// inverse dynamics plus what the plant adds and the paper's controller does
// not model: the armature's J·q̈ and the linkage damping's b·q̇.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <random>

#include "config_fixtures.hpp"
#include "leggo/control/leg_dynamics.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/sim/model_builder.hpp"
#include "sim_fixtures.hpp"

namespace leggo::sim {
namespace {

struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

TEST(SimInverseDynamics, KdlPlusArmatureAndDampingIsMjInverseOnTheRunModel) {
  const model::RobotModel& robot = test::bruce();
  SimOptions o = test::simOptions("ideal");  // no friction loss, no model error
  o.model.leg_collisions = false;
  const Simulator sim(robot, TerrainSpec{}, o);
  const mjModel* m = sim.model();
  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m));
  const double g = -m->opt.gravity[2];
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> rate(-6.0, 6.0), accel(-150.0, 150.0);
  int checked = 0;
  double worst = 0.0, largest_plant_term = 0.0;
  for (int n = 0; n < 100; ++n) {
    mj_resetData(m, d.get());
    d->qpos[2] = 3.0;  // high above the ground: no contact
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      const auto& lm = robot.legs[static_cast<std::size_t>(leg)];
      const control::LegDynamics dynamics(lm, Eigen::Vector3d(0, 0, -g));
      model::JointVector q, qd, qdd, tau;
      std::array<int, 3> dof{}, qadr{};
      for (int k = 0; k < 3; ++k) {
        const int j = mj_name2id(m, mjOBJ_JOINT, config::jointName(leg, k).c_str());
        ASSERT_GE(j, 0) << config::jointName(leg, k);
        dof[static_cast<std::size_t>(k)] = m->jnt_dofadr[j];
        qadr[static_cast<std::size_t>(k)] = m->jnt_qposadr[j];
        const auto& lim = lm.joints[static_cast<std::size_t>(k)];
        // Inside the limits with a margin: no limit constraint acts.
        q[k] = std::uniform_real_distribution<double>(lim.min + 0.05, lim.max - 0.05)(rng);
        qd[k] = rate(rng);
        qdd[k] = accel(rng);
        d->qpos[qadr[static_cast<std::size_t>(k)]] = q[k];
        d->qvel[dof[static_cast<std::size_t>(k)]] = qd[k];
        d->qacc[dof[static_cast<std::size_t>(k)]] = qdd[k];
      }
      dynamics.torques(q, qd, qdd, tau);
      mj_inverse(m, d.get());  // the other legs' settings do not reach this leg: the base is at rest
      for (int k = 0; k < 3; ++k) {
        const int a = dof[static_cast<std::size_t>(k)];
        const double plant = m->dof_armature[a] * qdd[k] + m->dof_damping[a] * qd[k];
        EXPECT_NEAR(tau[k] + plant, d->qfrc_inverse[a], 1e-6) << "leg " << leg << " joint " << k;
        worst = std::max(worst, std::abs(tau[k] + plant - d->qfrc_inverse[a]));
        largest_plant_term = std::max(largest_plant_term, std::abs(plant));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 100 * 6 * 3);
  // The armature and damping the model carries are real: leaving them out
  // would miss by this much (so the comparison above can fail).
  EXPECT_GT(largest_plant_term, 0.5);
  std::printf("leg dynamics + armature + damping vs mj_inverse: worst %.2e N·m; plant terms up to %.2f N·m\n", worst,
              largest_plant_term);
}

}  // namespace
}  // namespace leggo::sim
