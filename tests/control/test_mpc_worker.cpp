// The MPC's worker thread and the triple buffer it hands work through:
// values cross whole (never a slot half written), the newest wins, a plan
// equals the one a solve on this thread gives for the same request, and
// the tick's side allocates nothing.
#include <gtest/gtest.h>

#include <thread>

#include "leggo/control/mpc_worker.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "mpc_fixtures.hpp"

namespace leggo::control {
namespace {

struct Stamped {
  long number = 0;
  std::array<long, 256> copies{};  // each a copy of number: a torn slot would mix two
};

TEST(TripleBuffer, HandsOverWholeValuesTheNewestLast) {
  TripleBuffer<Stamped> buffer;
  constexpr long kValues = 1000000;
  std::thread producer([&] {
    for (long n = 1; n <= kValues; ++n) {
      Stamped& s = buffer.writeSlot();
      s.number = n;
      s.copies.fill(n);
      buffer.publish();
    }
  });
  long last = 0, taken = 0, torn = 0, backwards = 0;
  while (last < kValues) {
    if (!buffer.take()) continue;
    const Stamped& s = buffer.readSlot();
    ++taken;
    for (long c : s.copies) torn += c != s.number ? 1 : 0;
    backwards += s.number <= last ? 1 : 0;
    last = s.number;
  }
  producer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GE(taken, 1);
  EXPECT_FALSE(buffer.take());  // nothing newer than the last
  EXPECT_EQ(buffer.readSlot().number, kValues);
}

CentroidalMpcModel model() { return test::bruceMpcModel(10, 0.03); }

// A tripod standing on FL, RL, MR for the first half of the horizon and on
// the others for the second, the body moving at `vx`.
void fill(CentroidalMpcInput& in, double vx) {
  const double height = test::bruce().stance_height;
  in.now = {};
  in.now.position = {0.0, 0.0, height};
  in.now.velocity = {vx, 0.0, 0.0};
  for (std::size_t k = 0; k < kMpcMaxSteps; ++k) {
    in.reference[k] = {};
    in.reference[k].position = {0.3 * 0.03 * static_cast<double>(k + 1), 0.0, height};
    in.reference[k].velocity = {0.3, 0.0, 0.0};
    for (std::size_t leg = 0; leg < 6; ++leg) {
      in.contact[k][leg] = (leg % 2 == 0) == (k < 5);
      const Eigen::Vector3d nominal = test::bruce().legs[leg].nominal_foothold;
      in.foot[k][leg] = {nominal.x(), nominal.y(), 0.0};
    }
  }
}

TEST(MpcWorker, EachPlanIsTheSolveOfItsRequest) {
  const CentroidalMpcModel m = model();
  MpcWorker worker(m);
  CentroidalMpcData here(m);
  CentroidalMpcInput in;
  for (int k = 0; k < 5; ++k) {
    const double vx = 0.1 * k;
    fill(worker.request(), vx);
    const long number = worker.post();
    worker.waitFor(number);
    ASSERT_TRUE(worker.take());
    const MpcPlan& plan = worker.plan();
    EXPECT_EQ(plan.request, number);
    ASSERT_EQ(plan.status, QpStatus::Solved);
    fill(in, vx);
    const CentroidalMpcResult& r = solveCentroidalMpc(m, in, here);
    EXPECT_EQ(plan.unknowns, r.unknowns);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      EXPECT_EQ(plan.force[0][leg], r.force[leg]) << "leg " << leg;  // the same code on the same input: bit for bit
      if (!in.contact[7][leg]) {
        EXPECT_EQ(plan.force[7][leg], Eigen::Vector3d::Zero());
      }
    }
    EXPECT_GT(plan.force[7][1].z(), 0.0);  // the second tripod carries the later steps
  }
  EXPECT_EQ(worker.solved(), 5);
}

TEST(MpcWorker, TheNewestRequestWinsAndTheTickSideAllocatesNothing) {
  const CentroidalMpcModel m = model();
  MpcWorker worker(m);
  long last = 0;
  const diagnostics::ThreadAllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    fill(worker.request(), 0.001 * k);  // the whole request: its slot holds an older one
    last = worker.post();
    (void)worker.take();
  }
  const std::size_t allocations = counter.count();
  worker.waitFor(last);
  (void)worker.take();  // false when the loop above already took the last plan
  EXPECT_EQ(worker.plan().request, last);
  EXPECT_EQ(allocations, 0u);
  EXPECT_LE(worker.solved(), 200);  // overtaken requests are skipped, never queued
  EXPECT_GE(worker.solved(), 1);
  EXPECT_EQ(worker.plan().status, QpStatus::Solved);
  EXPECT_GT(worker.plan().unknowns, 0);
}

}  // namespace
}  // namespace leggo::control
