#pragma once
// The rig's real-time loop: per sample, sleep to the period's start (clock_nanosleep,
// TIMER_ABSTIME), read the measurement through RigIo, step the controller, check, write the
// command. Stops safely (RigIo::stop: zero commands, the plant told) at the end of the run or
// on timeout, too many lost or late samples, a non-finite value, an end stop, a command outside
// the gain file's limits, a bad datagram, the plant's Stop, or an interruption. Traces and
// timing rows are reserved before the loop: the loop does not allocate.
#include <array>
#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

#include "model/types.hpp"
#include "results/rig_run.hpp"
#include "rig/controller.hpp"
#include "rig/io.hpp"

namespace tras::rig {

struct LoopOptions {
  double Ts = 0.01;
  std::uint32_t samples = 0;     ///< N + 1 (k = 0..N)
  double timeout_s = 0.1;        ///< no valid measurement for this long: Timeout
  std::uint32_t max_lost = 25;   ///< samples without a measurement in their period: Lost beyond
  std::uint32_t max_late = 25;   ///< late / out-of-order datagrams: OutOfOrder beyond
  double connect_timeout_s = 5;  ///< the first measurement must come within this
  double lead_s = 0.001;         ///< wake this long before a measurement is due
  model::Limits angle_limits;    ///< an angle at or beyond its end stop: EndStop
};

/// One sample as the rig saw it.
struct RigRow {
  std::uint32_t seq = 0;
  double r_h = 0, r_v = 0;
  std::array<double, 4> y{};
  std::array<double, 2> u{}, u_sat{};
  sim::Estimates est;
  std::uint32_t limits = 0;
};

struct LoopResult {
  StopReason reason = StopReason::None;
  std::string detail;
  std::uint32_t samples_run = 0, lost = 0, late = 0, bad = 0, stop_datagrams = 0;
  std::array<double, 2> final_command{0, 0};
};

/// Runs the loop; `r_h`, `r_v` hold the references per sample (size >= o.samples). `rows` and
/// `timing` are cleared and reserved. `interrupted` (set by a signal handler) stops the loop.
LoopResult runRigLoop(RigIo& io, GainController& ctrl, const std::vector<double>& r_h,
                      const std::vector<double>& r_v, const LoopOptions& o,
                      std::vector<RigRow>& rows, std::vector<results::TimingRow>& timing,
                      const volatile std::sig_atomic_t* interrupted);

}  // namespace tras::rig
