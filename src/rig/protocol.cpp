#include "rig/protocol.hpp"

#include <cmath>
#include <cstring>

namespace tras::rig {
namespace {

// Little-endian fields, written byte by byte (the host's byte order does not matter).
class Writer {
 public:
  explicit Writer(Buffer& b) : b_(b) {}
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put(bits, 8);
  }
  std::size_t size() const { return n_; }

 private:
  void put(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b_[n_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  Buffer& b_;
  std::size_t n_ = 0;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* d) : d_(d) {}
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::int64_t i64() { return static_cast<std::int64_t>(get(8)); }
  double f64() {
    const std::uint64_t bits = get(8);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }

 private:
  std::uint64_t get(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(d_[n_++]) << (8 * i);
    return v;
  }
  const std::uint8_t* d_;
  std::size_t n_ = 0;
};

void header(Writer& w, const Header& h) {
  w.u32(kMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(h.type));
  w.u32(h.seq);
  w.u32(0);  // reserved
  w.i64(h.stamp_ns);
}

}  // namespace

const char* reasonName(StopReason r) {
  switch (r) {
    case StopReason::None:
      return "none";
    case StopReason::Finished:
      return "finished";
    case StopReason::Timeout:
      return "timeout";
    case StopReason::Lost:
      return "lost";
    case StopReason::OutOfOrder:
      return "out_of_order";
    case StopReason::NonFinite:
      return "non_finite";
    case StopReason::EndStop:
      return "end_stop";
    case StopReason::CommandLimit:
      return "command_limit";
    case StopReason::BadDatagram:
      return "bad_datagram";
    case StopReason::Interrupted:
      return "interrupted";
    case StopReason::PeerStopped:
      return "peer_stopped";
    case StopReason::PlantFailed:
      return "plant_failed";
    case StopReason::Mismatch:
      return "mismatch";
  }
  return "unknown";
}

const char* errorName(DecodeError e) {
  switch (e) {
    case DecodeError::None:
      return "ok";
    case DecodeError::Short:
      return "too short";
    case DecodeError::Magic:
      return "wrong magic";
    case DecodeError::Version:
      return "wrong protocol version";
    case DecodeError::Type:
      return "unknown type";
    case DecodeError::Size:
      return "wrong size for its type";
    case DecodeError::NonFinite:
      return "non-finite value";
  }
  return "unknown";
}

std::size_t encode(const Measurement& m, Buffer& b) {
  Writer w(b);
  header(w, m.h);
  for (double v : m.y) w.f64(v);
  w.u32(m.limits);
  return w.size();
}

std::size_t encode(const CommandMsg& c, Buffer& b) {
  Writer w(b);
  header(w, c.h);
  w.i64(c.echo_ns);
  for (double v : c.u) w.f64(v);
  return w.size();
}

std::size_t encode(const Hello& h, Buffer& b) {
  Writer w(b);
  header(w, h.h);
  w.f64(h.Ts);
  w.u32(h.samples);
  return w.size();
}

std::size_t encode(const StopMsg& s, Buffer& b) {
  Writer w(b);
  header(w, s.h);
  w.u16(static_cast<std::uint16_t>(s.reason));
  w.u16(0);
  return w.size();
}

Decoded decode(const std::uint8_t* data, std::size_t n) {
  Decoded d;
  auto fail = [&](DecodeError e) {
    d.error = e;
    return d;
  };
  if (n < kHeaderSize) return fail(DecodeError::Short);
  Reader r(data);
  if (r.u32() != kMagic) return fail(DecodeError::Magic);
  if (r.u16() != kProtocolVersion) return fail(DecodeError::Version);
  const std::uint16_t type = r.u16();
  Header h;
  h.seq = r.u32();
  (void)r.u32();
  h.stamp_ns = r.i64();
  switch (type) {
    case static_cast<std::uint16_t>(Type::Measurement): {
      if (n != kMeasurementSize) return fail(DecodeError::Size);
      h.type = Type::Measurement;
      d.measurement.h = h;
      for (double& v : d.measurement.y) {
        v = r.f64();
        if (!std::isfinite(v)) return fail(DecodeError::NonFinite);
      }
      d.measurement.limits = r.u32();
      break;
    }
    case static_cast<std::uint16_t>(Type::Command): {
      if (n != kCommandSize) return fail(DecodeError::Size);
      h.type = Type::Command;
      d.command.h = h;
      d.command.echo_ns = r.i64();
      for (double& v : d.command.u) {
        v = r.f64();
        if (!std::isfinite(v)) return fail(DecodeError::NonFinite);
      }
      break;
    }
    case static_cast<std::uint16_t>(Type::Hello): {
      if (n != kHelloSize) return fail(DecodeError::Size);
      h.type = Type::Hello;
      d.hello.h = h;
      d.hello.Ts = r.f64();
      if (!std::isfinite(d.hello.Ts)) return fail(DecodeError::NonFinite);
      d.hello.samples = r.u32();
      break;
    }
    case static_cast<std::uint16_t>(Type::Stop): {
      if (n != kStopSize) return fail(DecodeError::Size);
      h.type = Type::Stop;
      d.stop.h = h;
      d.stop.reason = static_cast<StopReason>(r.u16());
      break;
    }
    default:
      return fail(DecodeError::Type);
  }
  d.type = h.type;
  return d;
}

}  // namespace tras::rig
