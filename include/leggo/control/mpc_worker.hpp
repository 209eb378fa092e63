#pragma once
// The centroidal MPC on a thread of its own, so that a solve (about a
// millisecond: docs/results/tick_cost.md) never runs inside the 800 Hz
// tick. The tick posts a request (the state, reference, contacts and
// footholds) and takes the latest plan, both wait-free and allocation-free
// (triple buffers); the worker solves each request it finds, the newest
// first (a request overtaken before it was taken is skipped).
//
// On the robot the tick uses whatever plan is newest. A simulation that
// must give the same log for the same seed instead waits, at a fixed tick
// after posting, for that request's plan (waitFor): the plan then arrives at
// the same tick whatever the machine's load.
#include <array>
#include <atomic>
#include <thread>

#include "leggo/control/centroidal_mpc.hpp"
#include "leggo/control/triple_buffer.hpp"

namespace leggo::control {

/// A plan: the forces of every step of the horizon (the first is for now;
/// the later ones tide the tick over when a plan is late).
struct MpcPlan {
  long request = 0;  ///< the request it answers (0: none yet)
  QpStatus status = QpStatus::BadInput;
  int unknowns = 0;
  std::array<std::array<Eigen::Vector3d, model::kNumLegs>, kMpcMaxSteps> force{};  ///< N, world frame
};

class MpcWorker {
 public:
  explicit MpcWorker(const CentroidalMpcModel& model);  // starts the thread; throws std::invalid_argument
  ~MpcWorker();                                         // stops and joins it
  MpcWorker(const MpcWorker&) = delete;
  MpcWorker& operator=(const MpcWorker&) = delete;

  /// Tick side: the request to fill — all of it: the slot holds an older
  /// request — then post() it, which returns its number.
  CentroidalMpcInput& request() { return requests_.writeSlot().input; }
  long post();

  /// Tick side: takes the newest plan published since the last call, if
  /// any; plan() is then it. Wait-free.
  bool take() { return plans_.take(); }
  const MpcPlan& plan() const { return plans_.readSlot(); }

  /// Blocks until the plan of request `number` (or a later one) has been
  /// published. For simulations, never for the robot's tick.
  void waitFor(long number) const;

  /// Plans published so far.
  long solved() const { return solved_.load(std::memory_order_acquire); }

 private:
  struct Request {
    long number = 0;
    CentroidalMpcInput input;
  };
  void run();

  CentroidalMpcModel model_;
  CentroidalMpcData data_;
  TripleBuffer<Request> requests_;
  TripleBuffer<MpcPlan> plans_;
  std::atomic<long> posted_{0};           // the newest request's number (written by the tick alone)
  std::atomic<long> answered_{0};         // the newest request whose plan is published
  std::atomic<long> solved_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace leggo::control
