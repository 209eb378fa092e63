// leggo's controller in a program of a team's own, linked from an installed
// prefix (find_package(leggo), examples/consumer/CMakeLists.txt): it loads
// Bruce's files from that prefix, builds the controller and walks it for
// five seconds at 0.3 m/s on a plant of its own, a kinematic one that puts
// every joint where the controller asks. On a real robot, the plant is the
// drives (docs/guide/hardware-driver.md); in leggo's simulator, MuJoCo.
//
// It prints how far the controller's own odometry (leg kinematics and the
// IMU) says the body went and the largest torque it asked for, as a share
// of the joint's rating. Exit 0; 1 if the walk did not go as commanded;
// 2 for files that do not load.
#include <cmath>
#include <cstdio>
#include <exception>

#include "leggo/config/robot_setup.hpp"
#include "leggo/control/controller.hpp"

namespace {

// The plant: joints where the Tip Controller put them, drives that deliver
// the torque asked (the SEA torque the contact detector reads), a level IMU.
void kinematicPlant(const leggo::control::Controller& c, const leggo::plant::JointCommand& asked,
                    leggo::plant::PlantState& s) {
  s.tau = asked.tau;
  for (int leg = 0; leg < 6; ++leg) {
    s.q.segment<3>(3 * leg) = c.tipController().leg(leg).q_des;
    s.qd.segment<3>(3 * leg) = c.tipController().leg(leg).qd_des;
  }
  s.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);  // m/s², standing level
  s.time += c.period();
}

}  // namespace

int main() {
  leggo::config::RobotFiles files;
  files.robot = LEGGO_DATA_DIR "/config/robots/bruce.yaml";
  files.controller = LEGGO_DATA_DIR "/config/controller.yaml";
  files.gaits = LEGGO_DATA_DIR "/config/gaits.yaml";
  leggo::config::RobotSetup setup;
  try {
    setup = leggo::config::loadRobotSetup(files);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leggo-consumer: %s\n", e.what());
    return 2;
  }
  leggo::control::Controller controller(setup.robot, setup.params, setup.gaits, setup.gait);
  leggo::plant::PlantState state;
  state.q = controller.standingPosture();
  leggo::plant::JointCommand command;
  const leggo::trajectory::Twist walk{0.3, 0.0, 0.0};  // m/s forward
  const double seconds = 5.0;
  double worst = 0.0;  // the largest |τ| asked, over the joint's peak rating
  for (long k = 0; k < std::lround(seconds / controller.period()); ++k) {
    controller.tick(state, walk, command);
    kinematicPlant(controller, command, state);
    for (int j = 0; j < leggo::plant::kNumJoints; ++j) {
      const auto& joint = setup.robot.legs[static_cast<std::size_t>(j / 3)].joints[static_cast<std::size_t>(j % 3)];
      worst = std::fmax(worst, std::fabs(command.tau[j]) / joint.peak_torque);
    }
  }
  const Eigen::Vector3d p = controller.estimate().position;
  std::printf("leggo-consumer: %s, %s gait, %.0f Hz: %.1f s at %.2f m/s commanded; odometry %.2f m forward, "
              "%.2f m sideways; largest torque %.0f %% of its rating\n",
              setup.robot.name.c_str(), setup.gait.c_str(), 1.0 / controller.period(), seconds, walk.vx, p.x(), p.y(),
              100.0 * worst);
  // Up to the commanded 1.5 m, less the gait's start from standing.
  const bool walked = p.x() > 0.5 * walk.vx * seconds && p.x() < 1.1 * walk.vx * seconds && std::fabs(p.y()) < 0.1;
  return walked && worst <= 1.0 && command.tau.allFinite() ? 0 : 1;
}
