// The protocol's TCP server: one message per connection, read to EOF with a byte cap and a
// wall-clock read timeout, any number of connections at once. Never blocks: the listening
// socket and every connection are non-blocking and registered with the owner's epoll set.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "net/fd.h"

namespace garcia::net {

// A connection that has ended, with what it carried.
struct TcpMessage {
  std::string bytes;           // everything read (at most cap + 1 bytes)
  std::uint32_t peer = 0;      // peer address, host order
  std::uint64_t peer_seq = 0;  // 0-based accept order among connections from this peer
  std::string error;           // empty: read to EOF; else why it was cut (timeout, cap, reset)
};

class TcpServer {
 public:
  using Clock = std::chrono::steady_clock;  // for read timeouts
  struct Options {
    std::size_t cap = 512;                         // longest message; longer ones are cut
    std::chrono::milliseconds read_timeout{2000};  // from accept to EOF
    std::size_t max_connections = 1000;            // open at once; more wait in the backlog
  };
  // Bind address:port (host order) and listen; connections are added to `epoll_fd`.
  // Throws std::runtime_error on failure.
  TcpServer(std::uint32_t address, std::uint16_t port, int epoll_fd, Options options);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  int listen_fd() const { return listen_.get(); }  // registered with the epoll set too
  std::uint16_t port() const { return port_; }     // bound port
  // Accept what is pending, read every open connection, and return those that ended (EOF,
  // error, cap or timeout), in the order they ended. Call when epoll reports anything.
  std::vector<TcpMessage> poll(Clock::time_point now);
  // Shutdown: accept what is pending, read what is there, and return every connection (ended
  // or not, unfinished ones with an error) so the owner can account for them; closes them all.
  std::vector<TcpMessage> close_all(Clock::time_point now);
  std::optional<Clock::time_point> next_deadline() const;         // earliest read timeout, if any
  std::size_t open_connections() const { return conns_.size(); }  // being read

 private:
  struct Conn {
    Fd fd;
    std::uint32_t peer = 0;
    std::uint64_t peer_seq = 0;
    Clock::time_point deadline;
    std::string bytes;
  };
  // Accept what is pending (up to max_connections open); a connection already read to its end
  // goes straight into `done`, the others are kept and watched.
  void accept_pending(Clock::time_point now, std::vector<TcpMessage>* done);
  TcpMessage finish(Conn& c, TcpMessage m);  // the ended connection's message
  // Read what is there; true when the connection has ended (message or error filled in).
  bool read_some(Conn& c, TcpMessage* out);

  Fd listen_;
  std::uint16_t port_;
  int epoll_fd_;
  Options options_;
  std::vector<std::unique_ptr<Conn>> conns_;         // open, in accept order
  std::map<std::uint32_t, std::uint64_t> accepted_;  // per-peer accept counter
};

}  // namespace garcia::net
