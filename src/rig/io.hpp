#pragma once
// The rig loop's I/O interface: what a user's rig driver implements (docs/rig-bringup.md,
// "Your own rig driver"). The loop (rig/loop.hpp) only reads measurements and writes commands
// through it; the UDP rehearsal (rig/udp_io.hpp) is one implementation.
#include <array>
#include <cstdint>

#include "rig/protocol.hpp"

namespace tras::rig {

/// One sample's measurement: y = [alpha_h, alpha_v, w_h, w_v] (rad, rad, rpm, rpm).
struct Sample {
  std::uint32_t seq = 0;      ///< sample index k
  std::int64_t stamp_ns = 0;  ///< when it was taken (CLOCK_MONOTONIC)
  std::array<double, 4> y{};
  std::uint32_t limits = 0;  ///< model::LimitFlag bits the plant reports (0 if unknown)
};

enum class ReadStatus {
  Ok,       ///< `out` holds sample k or a newer one
  Timeout,  ///< nothing for sample k before the deadline
  Stopped,  ///< the plant stopped (reason in ReadResult::peer_reason)
  Bad,      ///< a datagram that is not of this protocol (ReadResult::error)
};

struct ReadResult {
  ReadStatus status = ReadStatus::Timeout;
  unsigned late = 0;  ///< older samples discarded while waiting
  DecodeError error = DecodeError::None;
  StopReason peer_reason = StopReason::None;
};

class RigIo {
 public:
  virtual ~RigIo() = default;
  /// Before the loop: announce Ts and the number of samples, wait until `deadline_ns` for the
  /// first measurement (sample 0). False when none came (or the plant refused).
  virtual bool start(double Ts, std::uint32_t samples, std::int64_t deadline_ns, Sample& first) = 0;
  /// Waits until the measurement of sample `k` (or newer) arrives, or until `deadline_ns`.
  virtual ReadResult read(std::uint32_t k, std::int64_t deadline_ns, Sample& out) = 0;
  /// Sends the saturated command u = [u_h, u_v] that answers sample `s`.
  virtual void write(const Sample& s, const std::array<double, 2>& u) = 0;
  /// Safe stop: zero commands to the actuators, the plant told why. Called exactly once at the
  /// end of every run; must not throw. Returns the stop datagrams (or equivalents) sent.
  virtual unsigned stop(std::uint32_t next_seq, StopReason why) = 0;
};

}  // namespace tras::rig
