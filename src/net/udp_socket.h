// The protocol's UDP socket: bound to 0.0.0.0:<port> with SO_REUSEADDR and SO_BROADCAST, so that
// every endpoint on the port gets a copy of each broadcast (on loopback too: 127.255.255.255).
// Datagrams are sent with the endpoint's own address as source (IP_PKTINFO), so receivers can
// tell in-process senders apart. Non-blocking; poll fd() for POLLIN.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "net/fd.h"

namespace garcia::net {

struct Datagram {
  std::string bytes;         // payload (at most the read buffer; see truncated)
  std::size_t size = 0;      // real size on the wire
  std::uint32_t source = 0;  // source address, host order
  bool truncated = false;    // larger than the read buffer
};

class UdpSocket {
 public:
  // Bind 0.0.0.0:port. Throws std::runtime_error (with errno text and what to do) on failure.
  explicit UdpSocket(std::uint16_t port);
  int fd() const { return fd_.get(); }          // for poll/epoll
  std::uint16_t port() const { return port_; }  // bound port
  // Send one datagram to dest:port with source address `source` (0 = kernel's choice).
  // Returns an error text, or empty on success. Never blocks.
  std::string send_to(std::string_view bytes, std::uint32_t source, std::uint32_t dest,
                      std::uint16_t port);
  std::optional<Datagram> receive();  // the next datagram, or nullopt when none is ready

 private:
  Fd fd_;
  std::uint16_t port_;
};

}  // namespace garcia::net
