#pragma once
// RigIo over the rehearsal's UDP protocol: the rig side of `tras rig` talking to `tras plant`.
#include <netinet/in.h>

#include "rig/io.hpp"
#include "rig/udp.hpp"

namespace tras::rig {

class UdpRigIo : public RigIo {
 public:
  /// Binds an ephemeral loopback port; `plant` is the plant's address.
  explicit UdpRigIo(const sockaddr_in& plant);
  bool start(double Ts, std::uint32_t samples, std::int64_t deadline_ns, Sample& first) override;
  ReadResult read(std::uint32_t k, std::int64_t deadline_ns, Sample& out) override;
  void write(const Sample& s, const std::array<double, 2>& u) override;
  unsigned stop(std::uint32_t next_seq, StopReason why) override;
  /// What the plant answered Hello with, if it refused (Mismatch) or stopped.
  StopReason refused() const { return refused_; }

 private:
  sockaddr_in plant_;
  UdpSocket sock_;
  Buffer buf_{};
  StopReason refused_ = StopReason::None;
};

}  // namespace tras::rig
