#pragma once
// `tras plant`: the scenario's nonlinear model served in real time over the rehearsal protocol.
// The plant is the clock: at t0 + k Ts it sends the measurement of sample k, waits (until just
// before the next period) for the command answering it, and integrates the sample with the
// scenario's integrator (the engine's closed loop, sim::runClosedLoop, with the network in the
// controller's place: the same disturbances, noise, quantisation, limits and delay). A command
// that does not come in its period is a miss and the previous one is held; the plant stops
// (zero input) on the rig's Stop, on timeout, on too many late commands or on its own failure.
#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "results/rig_run.hpp"
#include "rig/protocol.hpp"
#include "rig/udp.hpp"
#include "sim/closed_loop.hpp"

namespace tras::rig {

struct PlantOptions {
  double timeout_s = 0.1;         ///< no command for this long: Timeout (zero input)
  double connect_timeout_s = 30;  ///< the rig's Hello must come within this
  std::uint32_t max_late = 25;    ///< commands missing their period: Lost beyond
  double start_delay_s = 0.02;    ///< first measurement this long after the Hello
  double guard_s = 0;             ///< stop waiting this long before the next period (0: Ts/20)
};

struct PlantResult {
  StopReason reason = StopReason::None;
  std::string detail;
  std::uint32_t samples_run = 0, late = 0, bad = 0, stop_datagrams = 0;
  std::array<double, 2> final_command{0, 0};
};

/// Serves `s` on `sock` (already bound) with the scenario's sampled inputs and run options
/// (engine::closedLoopInputs / closedLoopOptions: references, disturbances, noise, limits). `tr`
/// receives the plant's closed-loop trace (truncated at the stop), `timing` one row per sample.
/// `interrupted` (a signal handler's flag) stops it.
PlantResult servePlant(const config::Scenario& s, const sim::ClosedLoopInputs& in,
                       const sim::ClosedLoopOptions& run, UdpSocket& sock, const PlantOptions& o,
                       sim::ClosedLoopTrace& tr, std::vector<results::TimingRow>& timing,
                       const volatile std::sig_atomic_t* interrupted);

}  // namespace tras::rig
