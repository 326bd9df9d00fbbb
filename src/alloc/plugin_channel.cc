#include "alloc/plugin_channel.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace garcia::alloc::channel {

void Writer::put(const void* p, std::size_t n) {
  bytes_.append(static_cast<const char*>(p), n);
}

void Writer::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  put(s.data(), s.size());
}

void Writer::f64s(const double* v, std::size_t n) {
  u32(static_cast<std::uint32_t>(n));
  put(v, n * sizeof(double));
}

void Writer::i32s(const int* v, std::size_t n) {
  u32(static_cast<std::uint32_t>(n));
  put(v, n * sizeof(int));
}

void Writer::strs(const std::vector<std::string>& v) {
  u32(static_cast<std::uint32_t>(v.size()));
  for (const std::string& s : v) str(s);
}

void Reader::take(void* p, std::size_t n) {
  if (bytes_.size() - at_ < n) throw std::runtime_error("truncated frame");
  std::memcpy(p, bytes_.data() + at_, n);
  at_ += n;
}

std::uint32_t Reader::count(std::size_t item_size) {
  const std::uint32_t n = u32();
  if (static_cast<std::size_t>(n) * item_size > bytes_.size() - at_)
    throw std::runtime_error("truncated frame");
  return n;
}

std::string Reader::str() {
  std::string s(count(1), '\0');
  take(s.data(), s.size());
  return s;
}

std::vector<double> Reader::f64s() {
  std::vector<double> v(count(sizeof(double)));
  take(v.data(), v.size() * sizeof(double));
  return v;
}

std::vector<int> Reader::i32s() {
  std::vector<int> v(count(sizeof(int)));
  take(v.data(), v.size() * sizeof(int));
  return v;
}

std::vector<std::string> Reader::strs() {
  std::vector<std::string> v(count(sizeof(std::uint32_t)));
  for (std::string& s : v) s = str();
  return v;
}

namespace {

// Blocking: all n bytes, retrying on EINTR.
bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

// Waits for `events` on fd until the deadline: kOk when ready, kClosed on error or hangup.
Io wait_for(int fd, short events, Deadline deadline) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) return Io::kTimeout;
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return Io::kClosed;
    if (r == 0) continue;  // re-check the deadline
    if (p.revents & events) return Io::kOk;
    return Io::kClosed;  // POLLERR / POLLHUP without data
  }
}

Io write_until(int fd, const char* p, std::size_t n, Deadline deadline) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (const Io io = wait_for(fd, POLLOUT, deadline); io != Io::kOk) return io;
      continue;
    }
    return Io::kClosed;
  }
  return Io::kOk;
}

Io read_until(int fd, char* p, std::size_t n, Deadline deadline) {
  while (n > 0) {
    const ssize_t r = ::recv(fd, p, n, MSG_DONTWAIT);
    if (r > 0) {
      p += r;
      n -= static_cast<std::size_t>(r);
      continue;
    }
    if (r == 0) return Io::kClosed;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (const Io io = wait_for(fd, POLLIN, deadline); io != Io::kOk) return io;
      continue;
    }
    return Io::kClosed;
  }
  return Io::kOk;
}

}  // namespace

bool write_frame(int fd, const std::string& payload) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  return write_all(fd, reinterpret_cast<const char*>(&n), sizeof n) &&
         write_all(fd, payload.data(), payload.size());
}

bool read_frame(int fd, std::string* payload) {
  std::uint32_t n = 0;
  if (!read_all(fd, reinterpret_cast<char*>(&n), sizeof n) || n > kMaxFrame) return false;
  payload->assign(n, '\0');
  return read_all(fd, payload->data(), n);
}

Io write_frame_until(int fd, const std::string& payload, Deadline deadline) {
  if (payload.size() > kMaxFrame) return Io::kClosed;
  const auto n = static_cast<std::uint32_t>(payload.size());
  const Io io = write_until(fd, reinterpret_cast<const char*>(&n), sizeof n, deadline);
  return io == Io::kOk ? write_until(fd, payload.data(), payload.size(), deadline) : io;
}

Io read_frame_until(int fd, std::string* payload, Deadline deadline) {
  std::uint32_t n = 0;
  const Io io = read_until(fd, reinterpret_cast<char*>(&n), sizeof n, deadline);
  if (io != Io::kOk) return io;
  if (n > kMaxFrame) return Io::kClosed;
  payload->assign(n, '\0');
  return read_until(fd, payload->data(), n, deadline);
}

}  // namespace garcia::alloc::channel
