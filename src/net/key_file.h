// The team key file of the authenticated control (docs/security.md): one key a line,
// "<id> <hex secret>", '#' starts a comment, blank lines are skipped. The first key signs;
// every key listed verifies, so keys rotate without a flag day (add the new key second, then
// move it first, then drop the old one). Pure parsing plus one file read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "net/auth_crypto.h"

namespace garcia::net {

inline constexpr std::size_t kMinKeyBytes = 16;  // 128-bit secrets at least
inline constexpr std::size_t kMaxKeyBytes = 64;  // one SHA-256 block
inline constexpr std::size_t kMaxKeyIdChars = 16;

// One team key: its id (on the wire in every tag) and its secret.
struct TeamKey {
  std::string id;  // 1..16 of [A-Za-z0-9_-]
  Bytes secret;    // 16..64 bytes
};

// The keys of one key file, signing key first.
struct KeyRing {
  std::vector<TeamKey> keys;                               // at least one, ids distinct
  const TeamKey& signing() const { return keys.front(); }  // the first line's key
  const TeamKey* find(std::string_view id) const;          // nullptr when not listed
};

// Parse key file text; `origin` names it in errors. Throws std::invalid_argument naming the
// line and what is wrong (bad id, odd or non-hex secret, too short, duplicate id, no key).
KeyRing parse_key_file(std::string_view text, const std::string& origin);

// Read and parse the file at `path`. Throws std::invalid_argument when it cannot be read or
// parsed; logs a warning when group or others may read it.
KeyRing load_key_file(const std::string& path);

// True when `id` is a valid key id (1..16 of [A-Za-z0-9_-]).
bool valid_key_id(std::string_view id);

}  // namespace garcia::net
