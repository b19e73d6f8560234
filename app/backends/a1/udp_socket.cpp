#include "app/backends/a1/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace ptnav::app::a1 {

std::string UdpEndpoint::text() const {
  char buf[INET_ADDRSTRLEN] = {0};
  inet_ntop(AF_INET, &addr.sin_addr, buf, sizeof(buf));
  return fmt::format("{}:{}", buf, ntohs(addr.sin_port));
}

UdpEndpoint parse_endpoint(const std::string& s, const std::string& what) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= s.size())
    throw std::invalid_argument(fmt::format("{} '{}': expected HOST:PORT (e.g. 192.168.123.161:8082)", what, s));
  const std::string host = s.substr(0, colon);
  int port = 0;
  try {
    std::size_t used = 0;
    port = std::stoi(s.substr(colon + 1), &used);
    if (used != s.size() - colon - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("{} '{}': the port must be a number", what, s));
  }
  if (port < 1 || port > 65535) throw std::invalid_argument(fmt::format("{} '{}': port must be 1..65535", what, s));
  UdpEndpoint e;
  e.addr.sin_family = AF_INET;
  e.addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &e.addr.sin_addr) != 1) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* res = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res)
      throw std::invalid_argument(fmt::format("{} '{}': cannot resolve host '{}'", what, s, host));
    e.addr.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
    freeaddrinfo(res);
  }
  return e;
}

UdpSocket::UdpSocket(const std::string& bind_address, int port) {
  if (port < 0 || port > 65535) throw std::invalid_argument(fmt::format("UDP port {}: must be 0..65535", port));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw UdpError(fmt::format("cannot create a UDP socket: {}", std::strerror(errno)));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, bind_address.c_str(), &a.sin_addr) != 1) {
    ::close(fd_);
    throw std::invalid_argument(fmt::format("UDP bind address '{}': not an IPv4 address", bind_address));
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw UdpError(fmt::format("cannot bind UDP {}:{}: {}", bind_address, port, std::strerror(err)));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send_to(const UdpEndpoint& to, std::span<const std::uint8_t> data) {
  const ssize_t n = ::sendto(fd_, data.data(), data.size(), 0, reinterpret_cast<const sockaddr*>(&to.addr),
                             sizeof(to.addr));
  return n == static_cast<ssize_t>(data.size());
}

std::optional<UdpSocket::Received> UdpSocket::receive(std::span<std::uint8_t> buffer) {
  sockaddr_in from{};
  socklen_t len = sizeof(from);
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return std::nullopt;  // EAGAIN (nothing pending) or a transient error (ICMP refused)
  Received r;
  r.size = static_cast<std::size_t>(n);
  r.from.addr = from;
  return r;
}

int UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return -1;
  return ntohs(a.sin_port);
}

}  // namespace ptnav::app::a1
