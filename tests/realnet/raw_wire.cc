#include "raw_wire.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace realnet {
namespace {

sockaddr_in make_address(const std::string& ip, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, ip.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("not an IPv4 address: '" + ip + "'");
  }
  return a;
}

std::string errno_text(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

const sockaddr* as_sockaddr(const sockaddr_in* a) {
  return reinterpret_cast<const sockaddr*>(a);
}
sockaddr* as_sockaddr(sockaddr_in* a) {
  return reinterpret_cast<sockaddr*>(a);
}

std::string dotted(const sockaddr_in& a) {
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a.sin_addr, buf, sizeof buf);
  return buf;
}

void set_option(int fd, int level, int name, int value) {
  if (setsockopt(fd, level, name, &value, sizeof value) != 0) {
    throw std::runtime_error(errno_text("setsockopt"));
  }
}

bool wait_ready(int fd, short events, int timeout_ms) {
  pollfd p{fd, events, 0};
  int r;
  do {
    r = poll(&p, 1, timeout_ms);
  } while (r < 0 && errno == EINTR);
  return r > 0;
}

// Connect (non-blocking, with a timeout) from from_ip to to:port. Returns the socket or an
// error text in *error.
Fd connect_from(const std::string& from_ip, const sockaddr_in& to, int timeout_ms,
                std::string* error) {
  Fd s(socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!s) {
    *error = errno_text("socket");
    return Fd();
  }
  sockaddr_in from = make_address(from_ip, 0);
  if (bind(s.get(), as_sockaddr(&from), sizeof from) != 0) {
    *error = errno_text("bind " + from_ip);
    return Fd();
  }
  const int flags = fcntl(s.get(), F_GETFL);
  fcntl(s.get(), F_SETFL, flags | O_NONBLOCK);
  if (connect(s.get(), as_sockaddr(&to), sizeof to) != 0) {
    if (errno != EINPROGRESS) {
      *error = errno_text("connect " + dotted(to));
      return Fd();
    }
    if (!wait_ready(s.get(), POLLOUT, timeout_ms)) {
      *error = "connect " + dotted(to) + ": timed out";
      return Fd();
    }
    int so_error = 0;
    socklen_t len = sizeof so_error;
    getsockopt(s.get(), SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (so_error != 0) {
      *error = "connect " + dotted(to) + ": " + std::strerror(so_error);
      return Fd();
    }
  }
  fcntl(s.get(), F_SETFL, flags);
  return s;
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) close(fd_);
    fd_ = o.release();
  }
  return *this;
}

Fd::~Fd() {
  if (fd_ >= 0) close(fd_);
}

int Fd::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

Fd udp_socket(const std::string& ip, std::uint16_t port) {
  Fd s(socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (!s) throw std::runtime_error(errno_text("udp socket"));
  set_option(s.get(), SOL_SOCKET, SO_REUSEADDR, 1);
  set_option(s.get(), SOL_SOCKET, SO_BROADCAST, 1);
  sockaddr_in a = make_address(ip, port);
  if (bind(s.get(), as_sockaddr(&a), sizeof a) != 0) {
    throw std::runtime_error(errno_text("bind udp " + ip + ":" + std::to_string(port)));
  }
  return s;
}

void udp_send(const Fd& sock, const std::string& to_ip, std::uint16_t port,
              std::string_view bytes) {
  const sockaddr_in to = make_address(to_ip, port);
  if (sendto(sock.get(), bytes.data(), bytes.size(), 0, as_sockaddr(&to), sizeof to) < 0) {
    throw std::runtime_error(errno_text("sendto " + to_ip + ":" + std::to_string(port)));
  }
}

std::optional<Datagram> udp_receive(const Fd& sock, std::chrono::milliseconds timeout) {
  if (!wait_ready(sock.get(), POLLIN, static_cast<int>(timeout.count()))) return std::nullopt;
  std::string buf(65536, '\0');
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = recvfrom(sock.get(), buf.data(), buf.size(), 0, as_sockaddr(&from), &len);
  if (n < 0) return std::nullopt;
  buf.resize(static_cast<std::size_t>(n));
  return Datagram{std::move(buf), dotted(from)};
}

std::string tcp_send_once(const std::string& from_ip, const std::string& to_ip, std::uint16_t port,
                          std::string_view bytes, Clock::time_point deadline) {
  const sockaddr_in to = make_address(to_ip, port);
  std::string error;
  while (true) {
    Fd s = connect_from(from_ip, to, 2000, &error);
    if (s) {
      if (!write_all(s.get(), bytes)) return errno_text("send to " + to_ip);
      shutdown(s.get(), SHUT_WR);
      return "";
    }
    if (Clock::now() >= deadline) return error;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // listener not up yet
  }
}

bool tcp_throw(const std::string& from_ip, const std::string& to_ip, std::uint16_t port,
               std::string_view bytes) {
  std::string error;
  Fd s = connect_from(from_ip, make_address(to_ip, port), 1000, &error);
  if (!s) return false;
  const bool ok = write_all(s.get(), bytes);
  shutdown(s.get(), SHUT_WR);
  return ok;
}

Fd tcp_listen(const std::string& ip, std::uint16_t port) {
  Fd s(socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!s) throw std::runtime_error(errno_text("tcp socket"));
  set_option(s.get(), SOL_SOCKET, SO_REUSEADDR, 1);
  sockaddr_in a = make_address(ip, port);
  if (bind(s.get(), as_sockaddr(&a), sizeof a) != 0 || listen(s.get(), 64) != 0) {
    throw std::runtime_error(errno_text("listen tcp " + ip + ":" + std::to_string(port)));
  }
  return s;
}

std::optional<std::string> tcp_accept_read(const Fd& listener, std::chrono::milliseconds timeout,
                                           std::string* peer_ip) {
  if (!wait_ready(listener.get(), POLLIN, static_cast<int>(timeout.count()))) return std::nullopt;
  sockaddr_in peer{};
  socklen_t len = sizeof peer;
  Fd c(accept4(listener.get(), as_sockaddr(&peer), &len, SOCK_CLOEXEC));
  if (!c) return std::nullopt;
  if (peer_ip) *peer_ip = dotted(peer);
  std::string out;
  char buf[4096];
  while (out.size() < 65536 && wait_ready(c.get(), POLLIN, 2000)) {
    const ssize_t n = recv(c.get(), buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

std::string_view c_string(std::string_view bytes) {
  return bytes.substr(0, bytes.find('\0'));
}

std::vector<std::string> split_fields(std::string_view message) {
  std::vector<std::string> out;
  while (true) {
    const auto bar = message.find('|');
    out.emplace_back(message.substr(0, bar));
    if (bar == std::string_view::npos) return out;
    message.remove_prefix(bar + 1);
  }
}

bool is_dotted_quad(std::string_view s) {
  in_addr a{};
  const std::string z(s);
  return inet_pton(AF_INET, z.c_str(), &a) == 1;
}

}  // namespace realnet
