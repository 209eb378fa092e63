#pragma once
// The centroidal MPC as the tests set it up for Bruce: the shipped robot's
// mass and body inertia, the weights chosen on the tests' rigid body.
#include "bruce.hpp"
#include "leggo/control/centroidal_mpc.hpp"

namespace leggo::test {

inline constexpr double kMpcFriction = 0.8;  // the controller file's tip_controller.solver.friction
inline constexpr double kMpcNormalForceMax = 600.0;  // N

inline control::CentroidalMpcModel bruceMpcModel(int steps, double dt) {
  const model::RobotModel& robot = bruce();
  control::CentroidalMpcModel m;
  m.mass = robot.totalMass();
  m.inertia = robot.body.inertia.asDiagonal();
  m.steps = steps;
  m.dt = dt;
  // Height and attitude held hardest, horizontal position loosely (as in
  // Di Carlo et al.); the force weight chosen on the rigid body of
  // test_centroidal_mpc.cpp: with 1e-5 its running tripod drifts 0.55 m
  // sideways in 4 s, rising 9 cm and rolling; with 1e-6 it drifts 0.12 m
  // and holds its height and attitude.
  m.state_weight = {25.0, 25.0, 10.0, 1.0, 1.0, 50.0, 1.0, 1.0, 0.3, 2.0, 2.0, 1.0};
  m.force_weight = 1e-6;
  m.friction = kMpcFriction;
  m.normal_force_min = 0.0;
  m.normal_force_max = kMpcNormalForceMax;
  return m;
}

}  // namespace leggo::test
