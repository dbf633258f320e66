#pragma once
// A UDP socket on the IPv4 loopback for the rehearsal: bind, send to the peer, receive with an
// absolute CLOCK_MONOTONIC deadline (ppoll). No heap after open; errors at open are InputErrors.
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tras::rig {

/// "127.0.0.1:47800" -> address; only 127.0.0.0/8 (the rehearsal runs on one host: its
/// latency figures use one clock). InputError naming `option` otherwise.
sockaddr_in parseLoopback(const std::string& text, const std::string& option);

class UdpSocket {
 public:
  /// Binds to `local` (port 0: any free port). InputError when the address is in use.
  explicit UdpSocket(const sockaddr_in& local);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends to `peer`; false when the kernel refused (peer gone: ECONNREFUSED, ...).
  bool sendTo(const std::uint8_t* data, std::size_t n, const sockaddr_in& peer);
  /// Waits for one datagram until `deadline_ns` (CLOCK_MONOTONIC). Returns its size, 0 on
  /// timeout or interruption (EINTR), and sets `from`. Datagrams longer than `cap` are cut
  /// (their size is then reported as cap + 1 so that decode refuses them; so is an empty one).
  std::size_t recvUntil(std::uint8_t* data, std::size_t cap, std::int64_t deadline_ns,
                        sockaddr_in& from);
  std::uint16_t port() const;
  /// True when the last recvUntil returned early because a signal arrived (EINTR).
  bool interrupted() const { return interrupted_; }

 private:
  int fd_ = -1;
  bool interrupted_ = false;
};

}  // namespace tras::rig
