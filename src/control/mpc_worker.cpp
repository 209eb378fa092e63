#include "leggo/control/mpc_worker.hpp"

namespace leggo::control {

MpcWorker::MpcWorker(const CentroidalMpcModel& model) : model_(model), data_(model) {
  thread_ = std::thread([this] { run(); });
}

MpcWorker::~MpcWorker() {
  stop_.store(true, std::memory_order_release);
  posted_.fetch_add(1, std::memory_order_acq_rel);  // wake it
  posted_.notify_one();
  thread_.join();
}

long MpcWorker::post() {
  const long number = posted_.load(std::memory_order_relaxed) + 1;  // only this thread posts
  requests_.writeSlot().number = number;
  requests_.publish();
  posted_.store(number, std::memory_order_release);
  posted_.notify_one();
  return number;
}

void MpcWorker::waitFor(long number) const {
  for (long seen = answered_.load(std::memory_order_acquire); seen < number;
       seen = answered_.load(std::memory_order_acquire))
    answered_.wait(seen, std::memory_order_acquire);
}

void MpcWorker::run() {
  long seen = 0;
  for (;;) {
    posted_.wait(seen, std::memory_order_acquire);
    seen = posted_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    if (!requests_.take()) continue;  // woken for a request already solved
    const Request& r = requests_.readSlot();
    const CentroidalMpcResult& result = solveCentroidalMpc(model_, r.input, data_);
    MpcPlan& plan = plans_.writeSlot();
    plan.request = r.number;
    plan.status = result.status;
    plan.unknowns = result.unknowns;
    for (int k = 0; k < model_.steps; ++k) plannedForces(r.input, data_, k, plan.force[static_cast<std::size_t>(k)]);
    plans_.publish();
    solved_.fetch_add(1, std::memory_order_acq_rel);
    answered_.store(r.number, std::memory_order_release);
    answered_.notify_all();
  }
}

}  // namespace leggo::control
