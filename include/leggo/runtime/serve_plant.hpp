#pragma once
// What the serve loop (serve_loop.hpp) runs its controller against: the
// robot's drives, a driver process over shared memory (shm_plant.hpp), or a
// simulator in the same process (`leggo serve --plant sim`). Each tick:
// next() waits for the tick and gives what the sensors read (or nullptr: the
// plant fell silent, and silence() says how), the controller computes,
// apply() sends the command. The plant paces the loop.

#include <Eigen/Geometry>

#include "leggo/plant/plant_state.hpp"

namespace leggo::runtime {

/// Where the body really is, for a plant that knows (a simulator).
struct PlantTruth {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         ///< m, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body → world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();  ///< m/s, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero(); ///< rad/s, body
};

class ServePlant {
 public:
  virtual ~ServePlant() = default;
  /// Blocks until the next tick; the sensors' state, or nullptr when the plant has gone silent.
  virtual const plant::PlantState* next() = 0;
  virtual void apply(const plant::JointCommand& command) = 0;
  /// Why next() gave nullptr (a stable string: the state machine keeps the pointer as its stop reason).
  virtual const char* silence() const = 0;
  /// The plant's part of serve's summary: its timing and counts, on stdout.
  virtual void printSummary() const = 0;
  /// Lets go of the plant as serve ends with `exit_code` (a link that cannot
  /// be closed ends the process with that code: hardware::closeLinkWithin).
  virtual void release(int /*exit_code*/) {}
  /// The body's true pose and twist where the plant knows them (false: a robot's drives do not).
  virtual bool truth(PlantTruth& /*out*/) const { return false; }
};

}  // namespace leggo::runtime
