// The rehearsal's datagrams: every type round-trips bit for bit, the layout is the documented
// little-endian one (docs/rig-protocol.md), and a table of bad datagrams is refused by kind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "rig/protocol.hpp"

namespace {
using namespace tras::rig;

TEST(Protocol, MeasurementRoundTripsAndHasTheDocumentedLayout) {
  Measurement m;
  m.h.seq = 0x01020304u;
  m.h.stamp_ns = -2;
  m.y = {0.8, -0.3, 1234.5, -9.25e3};
  m.limits = 5;
  Buffer b{};
  ASSERT_EQ(encode(m, b), kMeasurementSize);
  EXPECT_EQ(kMeasurementSize, 60u);
  // Magic "TRAS", version 1, type 2, seq little-endian.
  EXPECT_EQ(std::memcmp(b.data(), "TRAS", 4), 0);
  EXPECT_EQ(b[4], 1);
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 2);
  EXPECT_EQ(b[8], 0x04);
  EXPECT_EQ(b[11], 0x01);
  EXPECT_EQ(b[16], 0xFE);  // stamp -2 as two's complement, low byte first
  EXPECT_EQ(b[23], 0xFF);
  double y0;
  std::memcpy(&y0, b.data() + 24, 8);  // this host is little-endian (x86-64, aarch64)
  EXPECT_EQ(y0, 0.8);
  const Decoded d = decode(b.data(), kMeasurementSize);
  ASSERT_EQ(d.error, DecodeError::None);
  ASSERT_EQ(d.type, Type::Measurement);
  EXPECT_EQ(d.measurement.h.seq, m.h.seq);
  EXPECT_EQ(d.measurement.h.stamp_ns, -2);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.measurement.y[i], m.y[i]);
  EXPECT_EQ(d.measurement.limits, 5u);
}

TEST(Protocol, CommandHelloAndStopRoundTrip) {
  Buffer b{};
  CommandMsg c;
  c.h.seq = 77, c.h.stamp_ns = 123456789012345LL, c.echo_ns = 42, c.u = {-1.0, 0.3125};
  ASSERT_EQ(encode(c, b), kCommandSize);
  Decoded d = decode(b.data(), kCommandSize);
  ASSERT_EQ(d.error, DecodeError::None);
  ASSERT_EQ(d.type, Type::Command);
  EXPECT_EQ(d.command.h.seq, 77u);
  EXPECT_EQ(d.command.h.stamp_ns, 123456789012345LL);
  EXPECT_EQ(d.command.echo_ns, 42);
  EXPECT_EQ(d.command.u[0], -1.0);
  EXPECT_EQ(d.command.u[1], 0.3125);

  Hello h;
  h.Ts = 0.01, h.samples = 301;
  ASSERT_EQ(encode(h, b), kHelloSize);
  d = decode(b.data(), kHelloSize);
  ASSERT_EQ(d.error, DecodeError::None);
  ASSERT_EQ(d.type, Type::Hello);
  EXPECT_EQ(d.hello.Ts, 0.01);
  EXPECT_EQ(d.hello.samples, 301u);

  StopMsg s;
  s.h.seq = 9, s.reason = StopReason::Timeout;
  ASSERT_EQ(encode(s, b), kStopSize);
  d = decode(b.data(), kStopSize);
  ASSERT_EQ(d.error, DecodeError::None);
  ASSERT_EQ(d.type, Type::Stop);
  EXPECT_EQ(d.stop.reason, StopReason::Timeout);
  EXPECT_STREQ(reasonName(d.stop.reason), "timeout");
}

struct BadCase {
  const char* what;
  DecodeError expected;
  void (*damage)(Buffer&, std::size_t&);
};

TEST(Protocol, BadDatagramsAreRefusedByKind) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  static double bad_value;
  const BadCase cases[] = {
      {"empty", DecodeError::Short, [](Buffer&, std::size_t& n) { n = 0; }},
      {"header cut", DecodeError::Short, [](Buffer&, std::size_t& n) { n = 23; }},
      {"wrong magic", DecodeError::Magic, [](Buffer& b, std::size_t&) { b[0] = 'X'; }},
      {"magic byte-swapped", DecodeError::Magic,
       [](Buffer& b, std::size_t&) { std::memcpy(b.data(), "SART", 4); }},
      {"version 0", DecodeError::Version, [](Buffer& b, std::size_t&) { b[4] = 0; }},
      {"version 2", DecodeError::Version, [](Buffer& b, std::size_t&) { b[4] = 2; }},
      {"version big-endian 1", DecodeError::Version,
       [](Buffer& b, std::size_t&) { b[4] = 0, b[5] = 1; }},
      {"unknown type 0", DecodeError::Type, [](Buffer& b, std::size_t&) { b[6] = 0; }},
      {"unknown type 9", DecodeError::Type, [](Buffer& b, std::size_t&) { b[6] = 9; }},
      {"one byte short", DecodeError::Size, [](Buffer&, std::size_t& n) { --n; }},
      {"one byte long", DecodeError::Size, [](Buffer&, std::size_t& n) { ++n; }},
      {"a command's size", DecodeError::Size, [](Buffer&, std::size_t& n) { n = kCommandSize; }},
      {"type says command", DecodeError::Size, [](Buffer& b, std::size_t&) { b[6] = 3; }},
      {"NaN angle", DecodeError::NonFinite,
       [](Buffer& b, std::size_t&) { std::memcpy(b.data() + 24, &bad_value, 8); }},
      {"NaN rotor speed", DecodeError::NonFinite,
       [](Buffer& b, std::size_t&) { std::memcpy(b.data() + 24 + 3 * 8, &bad_value, 8); }},
  };
  for (double v : {nan, inf, -inf}) {
    bad_value = v;
    for (const BadCase& c : cases) {
      SCOPED_TRACE(c.what);
      Measurement m;
      m.y = {0.1, 0.2, 300, 400};
      Buffer b{};
      std::size_t n = encode(m, b);
      c.damage(b, n);
      const Decoded d = decode(b.data(), n);
      EXPECT_EQ(d.error, c.expected) << errorName(d.error);
    }
  }
  // A command carrying a non-finite u is refused too.
  CommandMsg cmd;
  cmd.u = {0.1, nan};
  Buffer b{};
  EXPECT_EQ(decode(b.data(), encode(cmd, b)).error, DecodeError::NonFinite);
  Hello h;
  h.Ts = inf;
  EXPECT_EQ(decode(b.data(), encode(h, b)).error, DecodeError::NonFinite);
  EXPECT_STREQ(errorName(DecodeError::Version), "wrong protocol version");
}

}  // namespace
