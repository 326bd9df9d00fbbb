// The two transports of the protocol, named for logs, the tap and counters.
#pragma once

namespace garcia::net {

enum class Transport { kUdp, kTcp };  // UDP broadcast datagram or one-shot TCP connection

inline const char* transport_name(Transport t) {
  return t == Transport::kUdp ? "udp" : "tcp";
}

}  // namespace garcia::net
