#pragma once
// A non-blocking IPv4 UDP socket (POSIX), owned: bound to a local port, sending to and receiving
// from any peer. Misuse and set-up failures throw; the per-datagram calls never do.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <span>
#include <string>

#include <netinet/in.h>

namespace ptnav::app::a1 {

// An IPv4 address and port.
struct UdpEndpoint {
  sockaddr_in addr{};
  std::string text() const;  // "1.2.3.4:5"
  bool operator==(const UdpEndpoint& o) const {
    return addr.sin_addr.s_addr == o.addr.sin_addr.s_addr && addr.sin_port == o.addr.sin_port;
  }
};

// Parses "HOST:PORT" (HOST a dotted IPv4 address or a resolvable name); throws
// std::invalid_argument naming `what` (e.g. "--a1-address") on a bad value.
UdpEndpoint parse_endpoint(const std::string& host_port, const std::string& what);

// Thrown when the socket cannot be created or bound (port in use, no permission).
class UdpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class UdpSocket final {
 public:
  // Binds `bind_address` ("0.0.0.0" = any) : `port` (0 = any free port). Throws UdpError.
  UdpSocket(const std::string& bind_address, int port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Sends one datagram; false if the kernel refused it (counted by the caller).
  bool send_to(const UdpEndpoint& to, std::span<const std::uint8_t> data);
  // Receives one pending datagram into `buffer`; its size (possibly > buffer: truncated, the
  // real size is returned) and sender, or nothing when none is pending.
  struct Received {
    std::size_t size{0};
    UdpEndpoint from;
  };
  std::optional<Received> receive(std::span<std::uint8_t> buffer);
  // The locally bound port.
  int local_port() const;

 private:
  int fd_{-1};
};

}  // namespace ptnav::app::a1
