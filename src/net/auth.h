// Authenticated control (docs/security.md): the signer and verifier an Endpoint runs on every
// message it sends and receives. A tag is one extra trailing field, which thesis endpoints
// ignore (they read fields by position):
//   <message>|A1:<key id>:<counter, 16 hex>:<HMAC-SHA256-128, 32 hex>
// The HMAC is keyed per sender, HKDF-SHA256(team key, salt "garcia-arena control v1",
// info "<sender address>|<key id>"), and covers the channel ("udp", or "tcp><destination>" so
// a unicast cannot be replayed to another robot or as a broadcast) and every byte of the
// message up to the tag's last ':' (the message, key id and counter). The counter is per
// (sender, channel), starts at the sender's wall clock in nanoseconds (so a restart never
// reuses one) and grows by one a message; the receiver keeps a ReplayWindow per (sender,
// channel). Not thread-safe: one owner (the endpoint).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <concepts>
#include <string>
#include <string_view>
#include <utility>

#include "net/key_file.h"
#include "net/message.h"
#include "net/replay_window.h"
#include "net/transport.h"

namespace garcia::net {

enum class AuthMode {
  kOff,      // no tags sent; tags received are stripped unchecked (thesis behaviour)
  kSign,     // tags sent; tagged messages verified; untagged ones accepted and counted
  kRequire,  // tags sent; untagged, forged, replayed and wrong-key messages refused
};
const char* auth_mode_name(AuthMode m);                          // "off", "sign", "require"
std::optional<AuthMode> parse_auth_mode(std::string_view text);  // inverse of auth_mode_name

// What an endpoint authenticates with; mode kOff needs no keys.
struct AuthConfig {
  AuthMode mode = AuthMode::kOff;       // off by default: the wire is the thesis's
  std::shared_ptr<const KeyRing> keys;  // the team key file (required unless off)
};

inline constexpr std::size_t kTagMacBytes = 16;        // HMAC-SHA256 truncated to 128 bits
inline constexpr std::string_view kTagPrefix = "A1:";  // tag format version 1

// --control-auth MODE and --control-key FILE as endpoints take them: with a key the mode
// defaults to require, without one to off; sign and require need a key. Throws
// std::invalid_argument naming the option (a bad mode, an unreadable or malformed key file).
AuthConfig auth_config(const std::string& mode, const std::string& key_file);

// Messages that carry authority or a robot's claim, and so are tagged: every CONTROL (TARC
// parts included) and Q LOC, PREF, PREFC, XPREF, XPREFC, BID, DONE, IDLE. BEACON, WHERE and
// WHAT claim nothing and stay untagged.
bool needs_tag(const Body& body);

// Which channel a message travels on, bound into its tag.
struct AuthChannel {
  Transport transport = Transport::kUdp;  // UDP broadcast or TCP unicast
  std::uint32_t destination = 0;          // TCP: the receiver's address (host order)
};
std::string channel_text(const AuthChannel& c);  // "udp" or "tcp>10.77.0.11"

// A received message split into the message proper and its trailing tag, if it has a
// well-formed one (anything else stays in the message and the codec judges it).
struct TagView {
  std::string_view key_id;    // as on the wire
  std::uint64_t counter = 0;  // parsed from 16 hex digits
  std::string_view mac_hex;   // 32 lowercase hex digits
  std::string_view covered;   // the bytes the HMAC covers (message up to the tag's last ':')
};
struct SplitMessage {
  std::string_view message;    // the bytes for the codec (up to the first NUL, tag removed)
  std::optional<TagView> tag;  // the tag, when present
};
SplitMessage split_tag(std::string_view bytes);
// Not from a temporary string: the views would dangle once it is gone (a test did just that;
// ThreadSanitizer saw the use after free).
template <class S>
  requires std::same_as<S, std::string>  // an rvalue std::string only
SplitMessage split_tag(S&& bytes) = delete;

// The sender side: appends tags to outgoing messages of its own address.
class Signer {
 public:
  Signer(AuthConfig config, std::string own_address);  // throws std::invalid_argument: no keys
  bool active() const { return config_.mode != AuthMode::kOff; }  // tags are sent
  std::size_t overhead() const;  // bytes a tag adds ('|' included); 0 when off
  // `bytes` with its tag, the channel's next counter used. Unchanged when off.
  std::string sign(std::string_view bytes, const AuthChannel& channel);
  // The same with an explicit counter (tests and tools: replays, reordering).
  std::string sign_with_counter(std::string_view bytes, const AuthChannel& channel,
                                std::uint64_t counter) const;

 private:
  AuthConfig config_;
  std::string own_;
  Bytes key_;                                                    // own derived key, signing id
  std::map<std::pair<int, std::uint32_t>, std::uint64_t> next_;  // channel -> next counter
};

// The receiver side's verdict on one message.
struct AuthCheck {
  enum class Outcome {
    kVerified,   // tag valid and fresh (the window remembers it now)
    kUntagged,   // no tag where one belongs; accepted (sign mode), counted
    kNotNeeded,  // untagged and of a type that needs none (or mode off): accepted
    kRefused,    // not accepted: code and reason say why
  };
  Outcome outcome = Outcome::kRefused;
  std::string code;    // refused: untagged, unknown_key, bad_tag, replayed, too_old
  std::string reason;  // human-readable, for the tap and the log
  bool accepted() const { return outcome != Outcome::kRefused; }  // shorthand
};

class Verifier {
 public:
  explicit Verifier(AuthConfig config);  // throws std::invalid_argument: no keys (unless off)
  AuthMode mode() const { return config_.mode; }  // as configured
  // Judge `split` (whose message parsed as `m`, field 1 = `sender`) that came on `channel`.
  AuthCheck check(const SplitMessage& split, const Message& m, std::uint32_t sender,
                  const AuthChannel& channel);
  static constexpr std::size_t kMaxCachedKeys = 4096;  // derived keys kept (then re-derived)

 private:
  const Bytes& key_for(const std::string& sender, const TeamKey& key);
  AuthConfig config_;
  std::map<std::pair<std::string, std::string>, Bytes> keys_;      // (sender, id) -> key
  std::map<std::pair<std::uint32_t, int>, ReplayWindow> windows_;  // (sender, channel)
};

// The per-sender key: HKDF-SHA256 of the team key for `sender` (dotted) and the key's id.
Bytes derive_sender_key(const TeamKey& key, std::string_view sender);

}  // namespace garcia::net
