// The framed protocol between the host (plugin_process.h) and a plugin worker process
// (plugin_worker.h) over a socketpair: each frame is a 4-byte length, then that many bytes of
// fields packed in native byte order (both ends are the same binary on the same machine).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace garcia::alloc::channel {

// The first field of every request: what the worker is to do.
enum Op : std::uint8_t {
  kLoad = 1,  // dlopen a path and describe its entry points
  kSolve,     // centralized solve()
  kCreate,    // round create()
  kBegin,     // round begin()
  kAdvance,   // round advance()
};

constexpr std::uint32_t kMaxFrame = 256u << 20;  // a frame above this is refused (256 MiB)

// Appends fields to a frame.
class Writer {
 public:
  void u8(std::uint8_t v) { put(&v, sizeof v); }
  void i32(std::int32_t v) { put(&v, sizeof v); }
  void u32(std::uint32_t v) { put(&v, sizeof v); }
  void f64(double v) { put(&v, sizeof v); }
  void str(const std::string& s);                      // length, then the bytes
  void f64s(const double* v, std::size_t n);           // count, then the values
  void i32s(const int* v, std::size_t n);              // count, then the values
  void strs(const std::vector<std::string>& v);        // count, then each str()
  const std::string& bytes() const { return bytes_; }  // the frame's payload

 private:
  void put(const void* p, std::size_t n);
  std::string bytes_;  // payload so far
};

// Reads fields back in order; throws std::runtime_error on a truncated or oversized field.
class Reader {
 public:
  explicit Reader(std::string bytes) : bytes_(std::move(bytes)) {}
  std::uint8_t u8() { return get<std::uint8_t>(); }
  std::int32_t i32() { return get<std::int32_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  double f64() { return get<double>(); }
  std::string str();
  std::vector<double> f64s();
  std::vector<int> i32s();
  std::vector<std::string> strs();

 private:
  template <typename T>
  T get() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  void take(void* p, std::size_t n);
  std::uint32_t count(std::size_t item_size);  // an element count that fits what is left
  std::string bytes_;                          // the payload
  std::size_t at_ = 0;                         // read position
};

// Blocking I/O for the worker: false on end of file or error.
bool write_frame(int fd, const std::string& payload);
bool read_frame(int fd, std::string* payload);

// Host-side I/O on a non-blocking descriptor, bounded by a deadline.
enum class Io { kOk, kClosed, kTimeout };
using Deadline = std::chrono::steady_clock::time_point;
Io write_frame_until(int fd, const std::string& payload, Deadline deadline);
Io read_frame_until(int fd, std::string* payload, Deadline deadline);

}  // namespace garcia::alloc::channel
