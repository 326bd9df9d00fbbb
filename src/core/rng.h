// Seeded randomness owned by the run. No rand(), no std::random_device, no global stream.
//  - Rng: a seeded std::mt19937_64 stream for draws made in a fixed order by one thread.
//  - hash_draw(): a stateless uniform draw from a tuple of integers, for decisions whose order
//    across threads is not fixed (a fault injector's drop of message #seq from A to B).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <random>

namespace garcia {

// SplitMix64 finaliser: a good 64-bit mixing function (Steele, Lea, Flood 2014).
inline constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Hash of an ordered tuple of integers (seed first by convention).
inline std::uint64_t hash_tuple(std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = 0x6a09e667f3bcc909ULL;
  for (std::uint64_t p : parts) h = mix64(h ^ mix64(p));
  return h;
}

// Uniform double in [0, 1) from a tuple: the same tuple always gives the same value.
inline double hash_draw(std::initializer_list<std::uint64_t> parts) {
  return static_cast<double>(hash_tuple(parts) >> 11) * 0x1.0p-53;
}

// A seeded stream. Derive independent child streams with fork(tag), never by reseeding with
// small consecutive integers.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(mix64(seed)) {}
  std::uint64_t seed() const { return seed_; }                          // the seed it was made from
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(engine_); }  // [0,1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }  // [lo,hi)
  double normal(double mean, double stddev) {                           // Gaussian draw
    return std::normal_distribution<double>(mean, stddev)(engine_);
  }
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {          // [lo, hi] inclusive
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
  }
  Rng fork(std::uint64_t tag) const { return Rng(hash_tuple({seed_, tag})); }  // child stream

 private:
  std::uint64_t seed_;          // as given
  std::mt19937_64 engine_;      // the stream
};

}  // namespace garcia
