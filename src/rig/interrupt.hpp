#pragma once
// SIGINT / SIGTERM as a flag for the real-time loops (no SA_RESTART: a sleep or a wait for a
// datagram returns at once, and the loop stops safely). Restores the previous handlers.
#include <csignal>

namespace tras::rig {

class InterruptFlag {
 public:
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;
  /// The flag the loops poll (set by the handler).
  const volatile std::sig_atomic_t* flag() const;
  bool raised() const { return *flag() != 0; }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace tras::rig
