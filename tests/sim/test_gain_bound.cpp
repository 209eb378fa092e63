// The Tip Controller's shipped stiffness against the series spring's bound
// (docs/design/plant.md, "Choosing the gains"): a task-frame stiffness Kp
// appears at joint j as about Kp·|J_j|², J_j the tip Jacobian's column (the
// lever from the joint's axis to the foot); the spring behind the joint
// gives k·r², r the actuator's moment arm. An impedance stiffer than the
// spring is not passive once the SEA's dynamics and the bus delay are
// there. The bound is computed here from the robot, the plant profile and
// the kinematics, not taken from the controller.
#include <gtest/gtest.h>

#include <cstdio>

#include "bruce.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/sim/plant_loader.hpp"

namespace leggo {
namespace {

TEST(GainBound, TheShippedStiffnessIsUnderTheSeriesSpringsBoundAtEveryJoint) {
  const model::RobotModel& robot = test::bruce();
  const config::ControllerConfig controller = config::loadController(test::sourcePath("config/controller.yaml"));
  const sim::PlantProfile plant = sim::loadPlantProfile(test::sourcePath("config/plants/realistic.yaml"));
  const double k = plant.two_mass.spring_stiffness;  // N/m
  const double kp = controller.tip.impedance.kp.maxCoeff();
  ASSERT_GT(k, 0.0);
  std::array<double, 3> tightest{1e12, 1e12, 1e12};
  for (const model::LegModel& leg : robot.legs) {
    const model::IkResult ik = model::inverseKinematics(leg, leg.nominal_foothold);
    ASSERT_EQ(ik.status, model::IkStatus::Ok);
    const Eigen::Matrix3d J = model::tipJacobian(leg, ik.q);
    for (int j = 0; j < 3; ++j) {
      const double r = leg.joints[static_cast<std::size_t>(j)].peak_torque / robot.actuator.peak_force;  // m
      const double lever = J.col(j).norm();                                                              // m
      const double bound = k * r * r / (lever * lever);                                                  // N/m
      EXPECT_LT(kp, bound) << "leg " << static_cast<int>(leg.id) << " joint " << j;
      tightest[static_cast<std::size_t>(j)] = std::min(tightest[static_cast<std::size_t>(j)], bound);
    }
  }
  std::printf("series-spring bound on Kp in the nominal stance: coxa %.0f, femur %.0f, tibia %.0f N/m; shipped %.0f N/m\n",
              tightest[0], tightest[1], tightest[2], kp);
  // Independently of the Jacobian: the foot turns about the knee on the
  // tibia's own length, so the tibia's lever is that length.
  const model::LegModel& fl = robot.legs[0];
  const double r_tibia = fl.joints[2].peak_torque / robot.actuator.peak_force;
  EXPECT_NEAR(tightest[2], k * r_tibia * r_tibia / (fl.links.tibia * fl.links.tibia), 1e-6 * tightest[2]);
}

}  // namespace
}  // namespace leggo
