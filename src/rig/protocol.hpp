#pragma once
// The rig rehearsal's UDP protocol (docs/rig-protocol.md): one datagram per sample each way,
// fixed little-endian layout, magic "TRAS" + protocol version in every datagram. Encoding and
// decoding only (no sockets, no heap); decode() refuses anything that is not exactly a datagram
// of this version with finite values.
#include <array>
#include <cstddef>
#include <cstdint>

namespace tras::rig {

inline constexpr std::uint32_t kMagic = 0x53415254u;  ///< bytes "TRAS" little-endian
inline constexpr std::uint16_t kProtocolVersion = 1;

enum class Type : std::uint16_t { Hello = 1, Measurement = 2, Command = 3, Stop = 4 };

/// Why a side stopped (Stop datagrams, rig.json "stop_reason").
enum class StopReason : std::uint16_t {
  None = 0,
  Finished = 1,      ///< every sample of the scenario ran
  Timeout = 2,       ///< no valid datagram from the peer within the timeout
  Lost = 3,          ///< more samples without a datagram than allowed
  OutOfOrder = 4,    ///< more late / out-of-order datagrams than allowed
  NonFinite = 5,     ///< a measurement or command was not finite
  EndStop = 6,       ///< an angle at (or beyond) its end stop
  CommandLimit = 7,  ///< a command outside the gain file's limits
  BadDatagram = 8,   ///< wrong magic, version, type or size
  Interrupted = 9,   ///< SIGINT / SIGTERM
  PeerStopped = 10,  ///< the peer sent Stop
  PlantFailed = 11,  ///< the simulated plant failed (non-finite state, overspeed)
  Mismatch = 12,     ///< the peer's sample time or sample count differs
};
/// "finished", "timeout", ... ("none" for None; "unknown" outside the enum).
const char* reasonName(StopReason r);

/// Every datagram starts with this header (24 bytes).
struct Header {
  Type type = Type::Hello;
  std::uint32_t seq = 0;      ///< sample index k (Hello: 0)
  std::int64_t stamp_ns = 0;  ///< sender's CLOCK_MONOTONIC at sending
};

/// Plant -> rig, one per sample: y = [alpha_h, alpha_v, w_h, w_v] (rad, rad, rpm, rpm).
struct Measurement {
  Header h{Type::Measurement};
  std::array<double, 4> y{};
  std::uint32_t limits = 0;  ///< model::LimitFlag bits active at this sample
};

/// Rig -> plant, one per measurement: the saturated command u = [u_h, u_v] (±1 = ±24 V) that
/// answers measurement `h.seq`; echo_ns is that measurement's stamp.
struct CommandMsg {
  Header h{Type::Command};
  std::int64_t echo_ns = 0;
  std::array<double, 2> u{};
};

/// Rig -> plant before the run: the rig's sample time and sample count (checked by the plant).
struct Hello {
  Header h{Type::Hello};
  double Ts = 0;
  std::uint32_t samples = 0;  ///< N + 1
};

/// Either way: the sender stops (its commands are zero from now on).
struct StopMsg {
  Header h{Type::Stop};
  StopReason reason = StopReason::None;
};

inline constexpr std::size_t kHeaderSize = 24;
inline constexpr std::size_t kMeasurementSize = kHeaderSize + 4 * 8 + 4;  // 60
inline constexpr std::size_t kCommandSize = kHeaderSize + 8 + 2 * 8;      // 48
inline constexpr std::size_t kHelloSize = kHeaderSize + 8 + 4;            // 36
inline constexpr std::size_t kStopSize = kHeaderSize + 4;                 // 28
inline constexpr std::size_t kMaxDatagram = 64;

using Buffer = std::array<std::uint8_t, kMaxDatagram>;

/// Encoders: write the datagram into `b`, return its size.
std::size_t encode(const Measurement& m, Buffer& b);
std::size_t encode(const CommandMsg& c, Buffer& b);
std::size_t encode(const Hello& h, Buffer& b);
std::size_t encode(const StopMsg& s, Buffer& b);

enum class DecodeError { None, Short, Magic, Version, Type, Size, NonFinite };
/// "ok", "too short", "wrong magic", "wrong protocol version", "unknown type", "wrong size for
/// its type", "non-finite value".
const char* errorName(DecodeError e);

/// A decoded datagram: `type` says which member is meaningful.
struct Decoded {
  DecodeError error = DecodeError::None;
  Type type = Type::Hello;
  Measurement measurement;
  CommandMsg command;
  Hello hello;
  StopMsg stop;
};

/// Decodes `n` bytes; any defect is Decoded::error (the values are then unspecified).
Decoded decode(const std::uint8_t* data, std::size_t n);

}  // namespace tras::rig
