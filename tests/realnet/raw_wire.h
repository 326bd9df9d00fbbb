// Raw POSIX sockets for the real-network test programs (thesis_host, stray_host). They speak
// docs/protocol.md on their own, NOT through the project's net library, so that they are an
// independent implementation of the other end, as the thesis's AppController is.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace realnet {

using Clock = std::chrono::steady_clock;  // deadlines of the test programs

// An owned file descriptor (closed on destruction; movable, not copyable).
class Fd {
 public:
  Fd() = default;                                      // no descriptor
  explicit Fd(int fd) : fd_(fd) {}                     // take ownership
  Fd(Fd&& o) noexcept : fd_(o.release()) {}            // move
  Fd& operator=(Fd&& o) noexcept;                      // move-assign (closes ours)
  Fd(const Fd&) = delete;                              // not copyable
  Fd& operator=(const Fd&) = delete;                   // not copyable
  ~Fd();                                               // close
  int get() const { return fd_; }                      // the descriptor, -1 if none
  int release();                                       // give up ownership
  explicit operator bool() const { return fd_ >= 0; }  // holds a descriptor

 private:
  int fd_ = -1;  // owned descriptor
};

// One received datagram.
struct Datagram {
  std::string bytes;    // payload as received
  std::string from_ip;  // source address of the packet (dotted)
};

// UDP socket bound to ip:port with SO_REUSEADDR and SO_BROADCAST. Throws std::runtime_error.
Fd udp_socket(const std::string& ip, std::uint16_t port);
// Send one datagram to to_ip:port. Throws std::runtime_error when the kernel refuses.
void udp_send(const Fd& sock, const std::string& to_ip, std::uint16_t port, std::string_view bytes);
// Wait up to `timeout` for one datagram (max 65535 bytes); nullopt on timeout.
std::optional<Datagram> udp_receive(const Fd& sock, std::chrono::milliseconds timeout);

// One-shot TCP as the thesis does it: connect from from_ip (port chosen by the kernel) to
// to_ip:port, send all bytes, close. Retries refused/unreachable connects until `deadline`.
// Returns "" on success or the last error text.
std::string tcp_send_once(const std::string& from_ip, const std::string& to_ip, std::uint16_t port,
                          std::string_view bytes, Clock::time_point deadline);
// Like tcp_send_once but a single attempt with a short timeout, and no error if the peer
// resets: for stray traffic. Returns whether all bytes were written.
bool tcp_throw(const std::string& from_ip, const std::string& to_ip, std::uint16_t port,
               std::string_view bytes);

// Listening TCP socket on ip:port (SO_REUSEADDR). Throws std::runtime_error.
Fd tcp_listen(const std::string& ip, std::uint16_t port);
// Accept one connection within `timeout` and read it to EOF (at most 64 KiB, 2 s per read).
// Returns the bytes and sets *peer_ip; nullopt on timeout.
std::optional<std::string> tcp_accept_read(const Fd& listener, std::chrono::milliseconds timeout,
                                           std::string* peer_ip);

// The message as a C string sees it: bytes up to the first NUL.
std::string_view c_string(std::string_view bytes);
// Split on '|' exactly as the listings' explodeStr (empty fields kept).
std::vector<std::string> split_fields(std::string_view message);
// Strict dotted-quad check (four decimal octets 0..255).
bool is_dotted_quad(std::string_view s);

}  // namespace realnet
