#include "net/tcp_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/epoll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "net/address.h"

namespace garcia::net {

TcpServer::TcpServer(std::uint32_t address, std::uint16_t port, int epoll_fd, Options options)
    : port_(port), epoll_fd_(epoll_fd), options_(options) {
  listen_ = Fd(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!listen_.valid())
    throw std::runtime_error(std::string("TCP socket: ") + std::strerror(errno));
  int one = 1;
  ::setsockopt(listen_.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(address);
  if (::bind(listen_.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_.get(), SOMAXCONN) != 0) {
    throw std::runtime_error("cannot listen on TCP " + format_ipv4(address) + ":" +
                             std::to_string(port) + ": " + std::strerror(errno) +
                             " (is the address local and the port free? choose another)");
  }
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.fd = listen_.get();
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_.get(), &ev);
}

TcpServer::~TcpServer() = default;  // Fds close; closing removes them from the epoll set

void TcpServer::accept_pending(Clock::time_point now, std::vector<TcpMessage>* done) {
  while (conns_.size() < options_.max_connections) {
    sockaddr_in peer{};
    socklen_t len = sizeof peer;
    int fd = ::accept4(listen_.get(), reinterpret_cast<sockaddr*>(&peer), &len,
                       SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      return;  // EAGAIN: none pending (or EMFILE: try again at the next poll)
    }
    auto c = std::make_unique<Conn>();
    c->fd = Fd(fd);
    c->peer = ntohl(peer.sin_addr.s_addr);
    c->peer_seq = accepted_[c->peer]++;
    c->deadline = now + options_.read_timeout;
    // A one-shot sender has usually written and closed by now: read it at once, so a burst
    // of connections holds one descriptor at a time and never enters the epoll set.
    TcpMessage m;
    if (read_some(*c, &m)) {
      done->push_back(finish(*c, std::move(m)));
      continue;  // the Fd closes here
    }
    epoll_event ev{};
    ev.events = EPOLLIN | EPOLLRDHUP;
    ev.data.fd = fd;
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &ev);
    conns_.push_back(std::move(c));
  }
}

TcpMessage TcpServer::finish(Conn& c, TcpMessage m) {
  m.bytes = std::move(c.bytes);
  m.peer = c.peer;
  m.peer_seq = c.peer_seq;
  return m;
}

bool TcpServer::read_some(Conn& c, TcpMessage* out) {
  char buf[1024];
  for (;;) {
    ssize_t n = ::recv(c.fd.get(), buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      std::size_t room = options_.cap + 1 - std::min(c.bytes.size(), options_.cap + 1);
      c.bytes.append(buf, std::min(static_cast<std::size_t>(n), room));
      if (c.bytes.size() > options_.cap) {
        out->error = "longer than " + std::to_string(options_.cap) + " bytes";
        return true;
      }
      continue;
    }
    if (n == 0) return true;  // EOF: the message is complete
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return false;
    out->error = std::string("read error: ") + std::strerror(errno);
    return true;
  }
}

std::vector<TcpMessage> TcpServer::poll(Clock::time_point now) {
  // Connections accepted earlier first (in accept order), then the new ones: the order in
  // which messages end is accept order whenever they are complete when read.
  std::vector<TcpMessage> done;
  std::size_t keep = 0;
  for (std::size_t i = 0; i < conns_.size(); ++i) {
    Conn& c = *conns_[i];
    TcpMessage m;
    bool ended = read_some(c, &m);
    if (!ended && now >= c.deadline) {
      m.error =
          "read timeout after " + std::to_string(options_.read_timeout.count()) + " ms without EOF";
      ended = true;
    }
    if (ended) {
      done.push_back(finish(c, std::move(m)));
      conns_[i].reset();  // closes the fd (and leaves the epoll set)
    } else {
      if (keep != i) conns_[keep] = std::move(conns_[i]);
      ++keep;
    }
  }
  conns_.resize(keep);
  accept_pending(now, &done);
  return done;
}

std::vector<TcpMessage> TcpServer::close_all(Clock::time_point now) {
  std::vector<TcpMessage> all = poll(now);
  for (auto& c : conns_) {
    TcpMessage m;
    m.bytes = std::move(c->bytes);
    m.peer = c->peer;
    m.peer_seq = c->peer_seq;
    m.error = "endpoint closed before EOF";
    all.push_back(std::move(m));
  }
  conns_.clear();
  return all;
}

std::optional<TcpServer::Clock::time_point> TcpServer::next_deadline() const {
  std::optional<Clock::time_point> d;
  for (const auto& c : conns_) {
    if (!d || c->deadline < *d) d = c->deadline;
  }
  return d;
}

}  // namespace garcia::net
