#include "rig/clock.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstring>

namespace tras::rig {

std::int64_t nowNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleepUntil(std::int64_t t_ns) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t_ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(t_ns % 1000000000LL);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

RealtimeStatus enableRealtime(int priority) {
  RealtimeStatus s;
  if (priority > 0) {
    sched_param p{};
    p.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
      s.sched_fifo = true;
      s.priority = priority;
    } else {
      s.note += std::string("SCHED_FIFO not permitted (") + std::strerror(errno) + ")";
    }
  } else {
    s.note += "SCHED_FIFO not requested (--priority 0)";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    s.mlockall = true;
  } else {
    s.note += std::string(s.note.empty() ? "" : "; ") + "mlockall not permitted (" +
              std::strerror(errno) + ")";
  }
  return s;
}

void disableRealtime() {
  sched_param p{};
  p.sched_priority = 0;
  sched_setscheduler(0, SCHED_OTHER, &p);
  munlockall();
}

}  // namespace tras::rig
