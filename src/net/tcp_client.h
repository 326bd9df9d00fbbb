// The protocol's TCP client: one message per connection (connect, send, close), as the
// listings' sendTCP does. Connect has a timeout; the socket is bound to the sender's own
// address first, so the receiver sees who is talking.
//
// Retry policy: only a failed connect is retried (refused, unreachable, timed out), up to
// `connect_attempts` in total, sleeping retry_backoff, 2*retry_backoff, ... (wall time) in
// between. Once connected, the message is sent once and never repeated: a failure after the
// connect (reset, send timeout) is reported, because the receiver may already hold part of it.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace garcia::net {

struct TcpClientOptions {
  std::chrono::milliseconds connect_timeout{1000};  // per attempt
  std::chrono::milliseconds send_timeout{1000};     // to hand the bytes to the kernel
  int connect_attempts = 3;                         // total tries (>= 1)
  std::chrono::milliseconds retry_backoff{20};      // first pause; doubles each retry
};

struct TcpSendOutcome {
  bool connected = false;  // a connection was established (the receiver will see it)
  bool sent = false;       // all bytes were handed over and the connection closed
  int attempts = 0;        // connect attempts made
  std::string error;       // why not, when !sent
};

// Send `bytes` to dest:port from source:0 (source 0 = kernel's choice). Blocks for at most
// about attempts * connect_timeout + backoffs + send_timeout.
TcpSendOutcome tcp_send_one_shot(std::uint32_t source, std::uint32_t dest, std::uint16_t port,
                                 std::string_view bytes, const TcpClientOptions& options);

}  // namespace garcia::net
