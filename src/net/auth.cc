#include "net/auth.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "net/address.h"

namespace garcia::net {
namespace {

constexpr std::string_view kSalt = "garcia-arena control v1";
constexpr std::size_t kCounterHex = 16;
constexpr std::size_t kMacHex = 2 * kTagMacBytes;

bool lower_hex(std::string_view s) {
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

std::string hex(const std::uint8_t* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    s[2 * i] = digits[p[i] >> 4];
    s[2 * i + 1] = digits[p[i] & 15];
  }
  return s;
}

std::string counter_hex(std::uint64_t c) {
  char buf[kCounterHex + 1];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(c));
  return buf;
}

// The first kTagMacBytes of the HMAC as 32 hex digits.
std::string mac_of(const Bytes& key, const AuthChannel& ch, std::string_view covered) {
  const std::string channel = channel_text(ch);
  Sha256 full = hmac_sha256(key, {channel, "\n", covered});
  return hex(full.data(), kTagMacBytes);
}

void require_keys(const AuthConfig& c, const char* who) {
  if (c.mode != AuthMode::kOff && (!c.keys || c.keys->keys.empty())) {
    throw std::invalid_argument(std::string(who) + ": control auth " + auth_mode_name(c.mode) +
                                " needs a team key file (--control-key FILE)");
  }
}

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

AuthCheck refuse(std::string code, std::string reason) {
  AuthCheck c;
  c.outcome = AuthCheck::Outcome::kRefused;
  c.code = std::move(code);
  c.reason = std::move(reason);
  return c;
}

}  // namespace

const char* auth_mode_name(AuthMode m) {
  switch (m) {
    case AuthMode::kOff:
      return "off";
    case AuthMode::kSign:
      return "sign";
    case AuthMode::kRequire:
      return "require";
  }
  return "?";
}

std::optional<AuthMode> parse_auth_mode(std::string_view text) {
  if (text == "off") return AuthMode::kOff;
  if (text == "sign") return AuthMode::kSign;
  if (text == "require") return AuthMode::kRequire;
  return std::nullopt;
}

bool needs_tag(const Body& body) {
  if (is_control(body)) return true;
  return !(std::holds_alternative<Beacon>(body) || std::holds_alternative<QueryWhere>(body) ||
           std::holds_alternative<QueryWhat>(body));
}

std::string channel_text(const AuthChannel& c) {
  if (c.transport == Transport::kUdp) return "udp";
  return "tcp>" + format_ipv4(c.destination);
}

SplitMessage split_tag(std::string_view bytes) {
  std::size_t nul = bytes.find('\0');
  if (nul != std::string_view::npos) bytes = bytes.substr(0, nul);
  SplitMessage s;
  s.message = bytes;
  std::size_t bar = bytes.rfind('|');
  if (bar == std::string_view::npos) return s;
  std::string_view field = bytes.substr(bar + 1);
  if (field.substr(0, kTagPrefix.size()) != kTagPrefix) return s;
  std::string_view rest = field.substr(kTagPrefix.size());
  // <id>:<16 hex>:<32 hex>
  if (rest.size() < kCounterHex + kMacHex + 3) return s;
  std::string_view mac = rest.substr(rest.size() - kMacHex);
  std::string_view counter = rest.substr(rest.size() - kMacHex - 1 - kCounterHex, kCounterHex);
  std::string_view id = rest.substr(0, rest.size() - kMacHex - kCounterHex - 2);
  if (rest[rest.size() - kMacHex - 1] != ':' || rest[id.size()] != ':' || !valid_key_id(id) ||
      !lower_hex(counter) || !lower_hex(mac)) {
    return s;
  }
  TagView t;
  t.key_id = id;
  for (char c : counter)
    t.counter = t.counter * 16 + static_cast<std::uint64_t>(c <= '9' ? c - '0' : c - 'a' + 10);
  t.mac_hex = mac;
  t.covered = bytes.substr(0, bytes.size() - kMacHex);
  s.message = bytes.substr(0, bar);
  s.tag = t;
  return s;
}

Bytes derive_sender_key(const TeamKey& key, std::string_view sender) {
  std::string info(sender);
  info += '|';
  info += key.id;
  return hkdf_sha256(key.secret, kSalt, info, 32);
}

Signer::Signer(AuthConfig config, std::string own_address)
    : config_(std::move(config)), own_(std::move(own_address)) {
  require_keys(config_, ("endpoint " + own_).c_str());
  if (active()) key_ = derive_sender_key(config_.keys->signing(), own_);
}

std::size_t Signer::overhead() const {
  if (!active()) return 0;
  return 1 + kTagPrefix.size() + config_.keys->signing().id.size() + 1 + kCounterHex + 1 + kMacHex;
}

std::string Signer::sign(std::string_view bytes, const AuthChannel& channel) {
  if (!active()) return std::string(bytes);
  const std::pair<int, std::uint32_t> k{
      static_cast<int>(channel.transport),
      channel.transport == Transport::kTcp ? channel.destination : 0};
  auto it = next_.find(k);
  if (it == next_.end()) it = next_.emplace(k, wall_ns()).first;
  return sign_with_counter(bytes, channel, it->second++);
}

std::string Signer::sign_with_counter(std::string_view bytes, const AuthChannel& channel,
                                      std::uint64_t counter) const {
  if (!active()) return std::string(bytes);
  std::string out(bytes);
  out += '|';
  out += kTagPrefix;
  out += config_.keys->signing().id;
  out += ':';
  out += counter_hex(counter);
  out += ':';
  out += mac_of(key_, channel, out);
  return out;
}

Verifier::Verifier(AuthConfig config) : config_(std::move(config)) {
  require_keys(config_, "verifier");
}

const Bytes& Verifier::key_for(const std::string& sender, const TeamKey& key) {
  auto it = keys_.find({sender, key.id});
  if (it != keys_.end()) return it->second;
  if (keys_.size() >= kMaxCachedKeys) keys_.clear();  // a flood of senders: derive again
  return keys_.emplace(std::make_pair(sender, key.id), derive_sender_key(key, sender))
      .first->second;
}

AuthCheck Verifier::check(const SplitMessage& split, const Message& m, std::uint32_t sender,
                          const AuthChannel& channel) {
  AuthCheck ok;
  ok.outcome = AuthCheck::Outcome::kNotNeeded;
  if (config_.mode == AuthMode::kOff) return ok;
  if (!split.tag) {
    if (!needs_tag(m.body)) return ok;
    if (config_.mode == AuthMode::kRequire) {
      return refuse("untagged", std::string("untagged ") + qualified_type_name(m.body) +
                                    " refused (control auth require)");
    }
    ok.outcome = AuthCheck::Outcome::kUntagged;
    return ok;
  }
  const TagView& t = *split.tag;
  const TeamKey* key = config_.keys->find(t.key_id);
  if (!key) {
    return refuse("unknown_key",
                  "tag names key id '" + std::string(t.key_id) + "', not in the team key file");
  }
  const std::string mac = mac_of(key_for(m.sender, *key), channel, t.covered);
  if (!equal_constant_time(reinterpret_cast<const std::uint8_t*>(mac.data()),
                           reinterpret_cast<const std::uint8_t*>(t.mac_hex.data()), mac.size())) {
    return refuse("bad_tag", "tag does not verify for sender " + m.sender + " on " +
                                 channel_text(channel) +
                                 " (forged, tampered or signed with another key)");
  }
  ReplayWindow& w = windows_[{sender, static_cast<int>(channel.transport)}];
  switch (w.accept(t.counter)) {
    case ReplayWindow::Verdict::kFresh:
      ok.outcome = AuthCheck::Outcome::kVerified;
      return ok;
    case ReplayWindow::Verdict::kReplayed:
      return refuse("replayed", "counter " + counter_hex(t.counter) + " from " + m.sender +
                                    " already seen (a replay)");
    case ReplayWindow::Verdict::kTooOld:
      return refuse("too_old", "counter " + counter_hex(t.counter) + " from " + m.sender +
                                   " is below the replay window (highest " +
                                   counter_hex(w.highest()) + ", window " +
                                   std::to_string(ReplayWindow::kWindow) + ")");
  }
  return refuse("bad_tag", "unreachable");
}

AuthConfig auth_config(const std::string& mode, const std::string& key_file) {
  AuthConfig a;
  if (!key_file.empty()) {
    a.keys = std::make_shared<KeyRing>(load_key_file(key_file));
    a.mode = AuthMode::kRequire;
  }
  if (mode.empty()) return a;
  const std::optional<AuthMode> m = parse_auth_mode(mode);
  if (!m) {
    throw std::invalid_argument("--control-auth '" + mode +
                                "' is not a mode; use off, sign or require");
  }
  if (*m != AuthMode::kOff && !a.keys) {
    throw std::invalid_argument("--control-auth " + mode +
                                " needs a team key file: add --control-key FILE "
                                "(network.control_key_file; docs/security.md)");
  }
  a.mode = *m;
  return a;
}

}  // namespace garcia::net
