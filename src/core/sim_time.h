// Simulated time: integer nanoseconds, so that ticks add up exactly and compare exactly.
#pragma once

#include <cmath>
#include <cstdint>

namespace garcia {

using SimNanos = std::int64_t;                        // a point or span of simulated time, in ns
inline constexpr SimNanos kNanosPerSecond = 1'000'000'000;  // ns in one simulated second

// Seconds (double) of a simulated time.
inline constexpr double to_seconds(SimNanos t) { return static_cast<double>(t) * 1e-9; }
// Simulated time of a span in seconds, rounded to the nearest nanosecond.
inline SimNanos from_seconds(double s) { return static_cast<SimNanos>(std::llround(s * 1e9)); }

}  // namespace garcia
