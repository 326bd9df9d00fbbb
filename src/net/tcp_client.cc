#include "net/tcp_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "net/fd.h"

namespace garcia::net {
namespace {

std::string errno_text(const char* what, int e) {
  return std::string(what) + ": " + std::strerror(e);
}

int wait_for(int fd, short events, std::chrono::milliseconds timeout) {
  pollfd p{fd, events, 0};
  for (;;) {
    int r = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (r < 0 && errno == EINTR) continue;
    return r;
  }
}

// One connect attempt; returns the connected socket or sets *error.
Fd connect_once(std::uint32_t source, std::uint32_t dest, std::uint16_t port,
                std::chrono::milliseconds timeout, std::string* error) {
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) {
    *error = errno_text("TCP socket", errno);
    return Fd();
  }
  if (source != 0) {
    int one = 1;
    // Pick the source port at connect() time (per 4-tuple), not at bind(): many short
    // connections from one address would otherwise exhaust the ephemeral ports.
    ::setsockopt(fd.get(), IPPROTO_IP, IP_BIND_ADDRESS_NO_PORT, &one, sizeof one);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(source);
    if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
      *error = errno_text("TCP bind to own address", errno);
      return Fd();
    }
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(dest);
  if (::connect(fd.get(), reinterpret_cast<sockaddr*>(&to), sizeof to) == 0) return fd;
  if (errno != EINPROGRESS) {
    *error = errno_text("TCP connect", errno);
    return Fd();
  }
  int r = wait_for(fd.get(), POLLOUT, timeout);
  if (r == 0) {
    *error = "TCP connect: timed out after " + std::to_string(timeout.count()) + " ms";
    return Fd();
  }
  int so_error = 0;
  socklen_t len = sizeof so_error;
  ::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &so_error, &len);
  if (r < 0 || so_error != 0) {
    *error = errno_text("TCP connect", r < 0 ? errno : so_error);
    return Fd();
  }
  return fd;
}

}  // namespace

TcpSendOutcome tcp_send_one_shot(std::uint32_t source, std::uint32_t dest, std::uint16_t port,
                                 std::string_view bytes, const TcpClientOptions& options) {
  TcpSendOutcome out;
  Fd fd;
  std::chrono::milliseconds backoff = options.retry_backoff;
  for (int attempt = 0; attempt < std::max(1, options.connect_attempts); ++attempt) {
    if (attempt > 0) {
      std::this_thread::sleep_for(backoff);
      backoff *= 2;
    }
    ++out.attempts;
    fd = connect_once(source, dest, port, options.connect_timeout, &out.error);
    if (fd.valid()) break;
  }
  if (!fd.valid()) return out;
  out.connected = true;
  out.error.clear();
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::send(fd.get(), bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) &&
        wait_for(fd.get(), POLLOUT, options.send_timeout) > 0) {
      continue;
    }
    out.error = n < 0 && errno != EAGAIN ? errno_text("TCP send", errno)
                                         : "TCP send: timed out after " +
                                               std::to_string(options.send_timeout.count()) + " ms";
    return out;
  }
  out.sent = true;  // closing the Fd ends the message (the receiver reads to EOF)
  return out;
}

}  // namespace garcia::net
