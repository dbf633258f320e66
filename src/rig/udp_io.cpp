#include "rig/udp_io.hpp"

#include <algorithm>

#include "rig/clock.hpp"

namespace tras::rig {
namespace {
sockaddr_in anyLoopbackPort() {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  return a;
}
}  // namespace

UdpRigIo::UdpRigIo(const sockaddr_in& plant) : plant_(plant), sock_(anyLoopbackPort()) {}

bool UdpRigIo::start(double Ts, std::uint32_t samples, std::int64_t deadline_ns, Sample& first) {
  Hello h;
  h.Ts = Ts;
  h.samples = samples;
  std::int64_t next_hello = 0;
  for (;;) {
    const std::int64_t now = nowNs();
    if (now >= deadline_ns) return false;
    if (now >= next_hello) {
      h.h.stamp_ns = now;
      const std::size_t n = encode(h, buf_);
      sock_.sendTo(buf_.data(), n, plant_);
      next_hello = now + 50'000'000;  // every 50 ms until the plant answers
    }
    sockaddr_in from{};
    const std::size_t n =
        sock_.recvUntil(buf_.data(), buf_.size(), std::min(next_hello, deadline_ns), from);
    if (n == 0) {
      if (sock_.interrupted()) return false;  // Ctrl-C while waiting: the loop stops
      continue;
    }
    const Decoded d = decode(buf_.data(), n);
    if (d.error != DecodeError::None) continue;
    if (d.type == Type::Stop) {
      refused_ = d.stop.reason;
      return false;
    }
    if (d.type == Type::Measurement && d.measurement.h.seq == 0) {
      first.seq = 0;
      first.stamp_ns = d.measurement.h.stamp_ns;
      first.y = d.measurement.y;
      first.limits = d.measurement.limits;
      return true;
    }
  }
}

ReadResult UdpRigIo::read(std::uint32_t k, std::int64_t deadline_ns, Sample& out) {
  ReadResult r;
  for (;;) {
    sockaddr_in from{};
    const std::size_t n = sock_.recvUntil(buf_.data(), buf_.size(), deadline_ns, from);
    if (n == 0) {
      r.status = ReadStatus::Timeout;
      return r;
    }
    const Decoded d = decode(buf_.data(), n);
    if (d.error != DecodeError::None) {
      r.status = ReadStatus::Bad;
      r.error = d.error;
      return r;
    }
    if (d.type == Type::Stop) {
      r.status = ReadStatus::Stopped;
      r.peer_reason = d.stop.reason;
      return r;
    }
    if (d.type != Type::Measurement) continue;
    const Measurement& m = d.measurement;
    if (m.h.seq < k) {
      ++r.late;
      continue;
    }
    out.seq = m.h.seq;
    out.stamp_ns = m.h.stamp_ns;
    out.y = m.y;
    out.limits = m.limits;
    r.status = ReadStatus::Ok;
    return r;
  }
}

void UdpRigIo::write(const Sample& s, const std::array<double, 2>& u) {
  CommandMsg c;
  c.h.seq = s.seq;
  c.h.stamp_ns = nowNs();
  c.echo_ns = s.stamp_ns;
  c.u = u;
  const std::size_t n = encode(c, buf_);
  sock_.sendTo(buf_.data(), n, plant_);
}

unsigned UdpRigIo::stop(std::uint32_t next_seq, StopReason why) {
  // Zero commands, then Stop, three times each: UDP may drop one; a gone plant hears nothing.
  unsigned sent = 0;
  for (int i = 0; i < 3; ++i) {
    CommandMsg c;
    c.h.seq = next_seq;
    c.h.stamp_ns = nowNs();
    c.u = {0.0, 0.0};
    std::size_t n = encode(c, buf_);
    sock_.sendTo(buf_.data(), n, plant_);
    StopMsg s;
    s.h.seq = next_seq;
    s.h.stamp_ns = nowNs();
    s.reason = why;
    n = encode(s, buf_);
    if (sock_.sendTo(buf_.data(), n, plant_)) ++sent;
  }
  return sent;
}

}  // namespace tras::rig
