// The plugin worker: the process that loads a plugin library and runs its code, so that a crash
// or a hang there ends only this process. It is this same program re-executed by the host
// (plugin_process.h) with GARCIA_ALLOC_PLUGIN_WORKER set, and answers framed requests
// (plugin_channel.h) until the host closes the channel.
#pragma once

#include <cstdint>
#include <cstring>

namespace garcia::alloc {

// Fill values the worker puts in output buffers before a plugin call: an entry still holding
// kUnwritten* was not written; one past the end still holding kGuard* was not overrun.
constexpr int kUnwrittenInt = -2147483647 - 1;                   // INT_MIN
constexpr int kGuardInt = -2147483647;                           // INT_MIN + 1
constexpr std::uint64_t kUnwrittenBits = 0x7ff8deadbeef0001ull;  // quiet NaNs with a payload
constexpr std::uint64_t kGuardBits = 0x7ff8deadbeef0002ull;
constexpr int kGuardEntries = 16;  // guard entries after every output buffer

inline double from_bits(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}
inline bool has_bits(double d, std::uint64_t b) {
  std::uint64_t x;
  std::memcpy(&x, &d, sizeof x);
  return x == b;
}

// Serves requests on `fd` until it closes; returns the exit status. Never throws.
int serve_plugin_worker(int fd);

}  // namespace garcia::alloc
