#include "rig/udp.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "rig/clock.hpp"
#include "util/error.hpp"

namespace tras::rig {

sockaddr_in parseLoopback(const std::string& text, const std::string& option) {
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? text : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  char* end = nullptr;
  const long p = port.empty() ? -1 : std::strtol(port.c_str(), &end, 10);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1 || p < 0 || p > 65535 || *end != '\0')
    throw InputError(
        "", option,
        "an IPv4 loopback address HOST:PORT (e.g. 127.0.0.1:47800), got '" + text + "'");
  if ((ntohl(a.sin_addr.s_addr) >> 24) != 127)
    throw InputError("", option,
                     "a loopback address (127.0.0.0/8): the rehearsal runs plant and rig on one "
                     "host, got '" +
                         text + "'");
  a.sin_port = htons(static_cast<std::uint16_t>(p));
  return a;
}

UdpSocket::UdpSocket(const sockaddr_in& local) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw InputError("", "socket", std::string("a UDP socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    char host[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &local.sin_addr, host, sizeof host);
    throw InputError("", "--port",
                     std::string("a free UDP port to bind ") + host + ":" +
                         std::to_string(ntohs(local.sin_port)) + " (" + std::strerror(e) + ")");
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::sendTo(const std::uint8_t* data, std::size_t n, const sockaddr_in& peer) {
  const ssize_t r =
      ::sendto(fd_, data, n, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  return r == static_cast<ssize_t>(n);
}

std::size_t UdpSocket::recvUntil(std::uint8_t* data, std::size_t cap, std::int64_t deadline_ns,
                                 sockaddr_in& from) {
  interrupted_ = false;
  for (;;) {
    socklen_t len = sizeof from;
    const ssize_t r =
        ::recvfrom(fd_, data, cap, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
    if (r >= 0)
      return r == 0 || static_cast<std::size_t>(r) > cap ? cap + 1 : static_cast<std::size_t>(r);
    if (errno == EINTR) {
      interrupted_ = true;
      return 0;
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) return 0;
    const std::int64_t left = deadline_ns - nowNs();
    if (left <= 0) return 0;
    pollfd p{fd_, POLLIN, 0};
    timespec ts{static_cast<time_t>(left / 1000000000LL), static_cast<long>(left % 1000000000LL)};
    const int k = ::ppoll(&p, 1, &ts, nullptr);
    if (k < 0 && errno == EINTR) {
      interrupted_ = true;
      return 0;
    }
    if (k == 0) return 0;
  }
}

std::uint16_t UdpSocket::port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

}  // namespace tras::rig
