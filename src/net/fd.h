// A file descriptor owned by one object: closed on destruction, movable, not copyable.
#pragma once

#include <unistd.h>

#include <utility>

namespace garcia::net {

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}  // take ownership (-1 = none)
  ~Fd() { reset(); }
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }          // the descriptor, or -1
  bool valid() const { return fd_ >= 0; }  // owns one
  void reset() {                           // close it now
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;  // owned descriptor
};

}  // namespace garcia::net
