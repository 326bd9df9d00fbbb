// The two primitives the authenticated control needs, from OpenSSL's libcrypto (no cryptography
// of our own): HKDF-SHA256 (RFC 5869) to derive per-sender keys, and HMAC-SHA256 (RFC 2104) to
// tag messages, plus a constant-time comparison. Thread-safe (no shared state).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace garcia::net {

using Bytes = std::vector<std::uint8_t>;      // key material
using Sha256 = std::array<std::uint8_t, 32>;  // a full HMAC-SHA256 output

// HKDF-SHA256(salt, ikm, info) -> `length` bytes (1..8160). Throws std::runtime_error if
// libcrypto fails (never for a peer's input: all arguments are our own).
Bytes hkdf_sha256(const Bytes& ikm, std::string_view salt, std::string_view info,
                  std::size_t length);

// HMAC-SHA256 of the concatenation of `parts` under `key` (no copy of the parts is made).
Sha256 hmac_sha256(const Bytes& key, std::initializer_list<std::string_view> parts);

// a == b over `n` bytes, in time independent of where they differ (CRYPTO_memcmp).
bool equal_constant_time(const std::uint8_t* a, const std::uint8_t* b, std::size_t n);

}  // namespace garcia::net
