#include "leggo/runtime/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <cerrno>
#include <cstring>

namespace leggo::runtime {

RealTimeStatus enableRealTime(int priority) {
  RealTimeStatus s;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    s.memory_locked = true;
  } else {
    s.message += std::string("mlockall refused (") + std::strerror(errno) + "); ";
  }
  // The kernel's default 50 µs timer slack would add itself to every wake-up.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  sched_param param{};
  param.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (rc == 0) {
    s.fifo = true;
    s.priority = priority;
  } else {
    s.message += std::string("SCHED_FIFO refused (") + std::strerror(rc) + "); running with normal priority";
  }
  return s;
}

}  // namespace leggo::runtime
