#pragma once
// Faults the simulated plant can suffer, injected at a time by a scenario
// (`faults:`, README "Scenario files"). What each does to the plant:
//  - limp: the drive gives no force (power lost); the joint feels only the
//    back-driven screw's viscous friction; its SEA torque reads zero.
//  - locked: the ball screw jams; the joint is held at its angle by the
//    series spring alone (the spring's stiffness times the arm squared), and
//    the SEA torque reads what the spring carries.
//  - broken_linkage: the actuator's force no longer reaches the joint (the
//    paper's mine failure: a tibia linkage); the joint swings free, and the
//    drive, pushing against nothing, reads zero spring force.
//  - weak: the actuator gives at most `fraction` of its peak force.
//  - encoder_frozen: the joint's encoder repeats the reading it had at the
//    fault; velocity from it is then zero.
//  - encoder_noise: bursts of noise on the joint's reading (`noise` rad,
//    standard deviation), while it lasts.
//  - torque_bias: the joint's SEA torque reads `bias` N·m off.
//  - imu_dropout: no new IMU sample while it lasts (the last one is held).
// A fault lasts `duration` seconds from `t`, or to the end of the run.

#include <limits>
#include <optional>
#include <string_view>
#include <vector>

namespace leggo::sim {

enum class FaultType : unsigned char {
  Limp,
  Locked,
  BrokenLinkage,
  Weak,
  EncoderFrozen,
  EncoderNoise,
  TorqueBias,
  ImuDropout
};
inline constexpr FaultType kFaultTypes[] = {FaultType::Limp,          FaultType::Locked,       FaultType::BrokenLinkage,
                                            FaultType::Weak,          FaultType::EncoderFrozen, FaultType::EncoderNoise,
                                            FaultType::TorqueBias,    FaultType::ImuDropout};
std::string_view toString(FaultType t);
std::optional<FaultType> faultTypeNamed(std::string_view name);
/// Whether the fault is on one joint of one leg (all but imu_dropout).
inline bool onJoint(FaultType t) { return t != FaultType::ImuDropout; }
/// Whether it acts on the actuator (limp, locked, broken_linkage, weak)
/// rather than on a sensor.
inline bool onActuator(FaultType t) {
  return t == FaultType::Limp || t == FaultType::Locked || t == FaultType::BrokenLinkage || t == FaultType::Weak;
}

struct Fault {
  FaultType type = FaultType::Limp;
  double t = 0.0;  ///< s, when it starts
  double duration = std::numeric_limits<double>::infinity();  ///< s
  int leg = -1;    ///< LegId order; −1 for imu_dropout
  int joint = -1;  ///< 0 coxa, 1 femur, 2 tibia; −1 for imu_dropout
  double fraction = 1.0;  ///< weak: share of the peak force left, (0, 1)
  double noise = 0.0;     ///< encoder_noise: rad, standard deviation
  double bias = 0.0;      ///< torque_bias: N·m

  bool activeAt(double time) const { return time >= t && time < t + duration; }
  int jointIndex() const { return 3 * leg + joint; }
};

using Faults = std::vector<Fault>;

}  // namespace leggo::sim
