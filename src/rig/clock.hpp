#pragma once
// Real-time basics of the rehearsal: CLOCK_MONOTONIC in nanoseconds, absolute sleeps
// (clock_nanosleep TIMER_ABSTIME), and the best real-time setting the process is permitted
// (SCHED_FIFO, mlockall): never a failure, only reported.
#include <cstdint>
#include <string>

namespace tras::rig {

/// CLOCK_MONOTONIC now, ns.
std::int64_t nowNs();
/// Sleeps until CLOCK_MONOTONIC reaches `t_ns` (returns at once when past; EINTR: returns early).
void sleepUntil(std::int64_t t_ns);

/// What the process got.
struct RealtimeStatus {
  bool sched_fifo = false, mlockall = false;
  int priority = 0;
  std::string note;  ///< why not, when not
};
/// Tries SCHED_FIFO at `priority` (0: skip) and mlockall(MCL_CURRENT | MCL_FUTURE).
RealtimeStatus enableRealtime(int priority);
/// Back to SCHED_OTHER and munlockall() after the loop (children, e.g. gnuplot for the report,
/// must not inherit a real-time policy).
void disableRealtime();

}  // namespace tras::rig
