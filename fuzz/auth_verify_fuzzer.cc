// libFuzzer target for the control-auth verifier (src/net/auth.cc, src/net/replay_window.cc),
// without sockets. A verifier holding the team key judges a series of messages; some are the
// fuzzer's raw bytes (an attacker who does not know the key), some are signed here with the
// key (a team member) and then replayed or tampered with.
//
// Input: byte 0: bit 0 mode (0 sign, 1 require). The rest is split on '\n' into records: one
// flag byte (bit 0 TCP; bits 1-2 what to do: 0 raw, 1 sign, 2 sign then tamper, 3 sign then
// replay; bits 3-7 the tampered offset) then, for signed records, 2 bytes of counter offset,
// then the message bytes.
//
// Invariants: never a crash; a refusal has a known code and a reason; raw bytes never verify
// (that would be a forgery); untagged is accepted only in sign mode and only for a type that
// needs a tag; a signed message verifies exactly when an independent model of the replay
// window (a set of counters) says its counter is fresh, and is refused as replayed or too old
// otherwise; a tampered copy and a replay never verify.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include "net/address.h"
#include "net/auth.h"
#include "net/codec.h"

namespace {

using namespace garcia::net;

[[noreturn]] void fail(const char* what, std::string_view message) {
  std::fprintf(stderr, "auth invariant broken: %s (message '%.*s')\n", what,
               static_cast<int>(message.size()), message.data());
  std::abort();
}

void check(bool ok, const char* what, std::string_view message) {
  if (!ok) fail(what, message);
}

const KeyRing& ring() {
  static const KeyRing r = parse_key_file(
      "k1 000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n"
      "old 00112233445566778899aabbccddeeff\n",
      "fuzz");
  return r;
}

// The replay window as a set: what ReplayWindow must agree with.
struct WindowModel {
  bool any = false;
  std::uint64_t highest = 0;
  std::set<std::uint64_t> seen;
  std::string verdict(std::uint64_t c) const {  // "fresh", "replayed", "too_old"
    if (!any || c > highest) return "fresh";
    if (highest - c >= ReplayWindow::kWindow) return "too_old";
    return seen.count(c) ? "replayed" : "fresh";
  }
  void accept(std::uint64_t c) {
    any = true;
    if (c > highest) highest = c;
    seen.insert(c);
  }
};

bool known_code(const std::string& code) {
  return code == "untagged" || code == "unknown_key" || code == "bad_tag" || code == "replayed" ||
         code == "too_old";
}

struct Judged {
  bool parsed = false;  // the codec accepted the message part
  AuthCheck check;      // the verdict, when parsed
};

Judged judge(Verifier& v, std::string_view bytes, Transport t) {
  Judged j;
  SplitMessage s = split_tag(bytes);
  ParseResult r = parse_message(s.message);
  if (!r.ok()) return j;
  j.parsed = true;
  const std::uint32_t sender = *parse_ipv4(r.message.sender);
  j.check = v.check(s, r.message, sender, AuthChannel{t, 0x0a000005});
  check(j.check.accepted() || (known_code(j.check.code) && !j.check.reason.empty()),
        "refusal without a known code and a reason", bytes);
  if (j.check.outcome == AuthCheck::Outcome::kUntagged) {
    check(v.mode() == AuthMode::kSign && !s.tag && needs_tag(r.message.body),
          "untagged accepted where it must not be", bytes);
  }
  if (v.mode() == AuthMode::kRequire && j.check.accepted() && needs_tag(r.message.body)) {
    check(j.check.outcome == AuthCheck::Outcome::kVerified, "require accepted an unverified",
          bytes);
  }
  return j;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const AuthMode mode = (data[0] & 1) ? AuthMode::kRequire : AuthMode::kSign;
  auto keys = std::make_shared<KeyRing>(ring());
  Verifier v(AuthConfig{mode, keys});
  std::map<std::pair<std::uint32_t, int>, WindowModel> model;  // (sender, transport)
  std::map<std::string, std::uint64_t> base;                   // sender -> its counter base
  std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view record = rest.substr(0, nl);
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (record.empty()) continue;
    const auto flags = static_cast<std::uint8_t>(record[0]);
    const Transport t = (flags & 1) ? Transport::kTcp : Transport::kUdp;
    const int op = (flags >> 1) & 3;
    if (op == 0) {
      const Judged j = judge(v, record.substr(1), t);
      check(!(j.parsed && j.check.outcome == AuthCheck::Outcome::kVerified),
            "raw bytes verified: a forgery", record);
      continue;
    }
    if (record.size() < 3) continue;
    const std::uint64_t step = static_cast<std::uint8_t>(record[1]) |
                               static_cast<std::uint64_t>(static_cast<std::uint8_t>(record[2]))
                                   << 8;
    const std::string_view message = record.substr(3);
    ParseResult r = parse_message(split_tag(message).message);
    if (!r.ok() || split_tag(message).tag || message.find('\0') != std::string_view::npos ||
        message.size() + Signer(AuthConfig{mode, keys}, "10.0.0.1").overhead() > kMaxMessageBytes) {
      continue;  // a team member signs well-formed messages that fit, only
    }
    const std::string sender = r.message.sender;
    auto b = base.try_emplace(sender, 1'000'000).first;
    const std::uint64_t counter = b->second + step - 32768;  // around the sender's base
    if (step > 32768) b->second = counter;  // forward steps move the base, as time does
    Signer signer(AuthConfig{mode, keys}, sender);
    const AuthChannel ch{t, t == Transport::kTcp ? 0x0a000005u : 0u};
    const std::string signed_bytes = signer.sign_with_counter(message, ch, counter);
    WindowModel& w = model[{*parse_ipv4(sender), static_cast<int>(t)}];
    const std::string expect = w.verdict(counter);
    const Judged j = judge(v, signed_bytes, t);
    check(j.parsed, "a signed well-formed message did not parse", signed_bytes);
    if (expect == "fresh") {
      check(j.check.outcome == AuthCheck::Outcome::kVerified, "fresh signed message refused",
            signed_bytes);
      w.accept(counter);
    } else {
      check(j.check.code == expect, "window verdict differs from the model", signed_bytes);
    }
    if (op == 2) {  // one byte of the covered part changed
      std::string tampered = signed_bytes;
      const std::size_t at = (flags >> 3) % (signed_bytes.size() - 32);
      tampered[at] = static_cast<char>(tampered[at] ^ 0x01);
      const Judged k = judge(v, tampered, t);
      check(!(k.parsed && k.check.outcome == AuthCheck::Outcome::kVerified &&
              split_tag(tampered).tag),
            "tampered message verified", tampered);
    } else if (op == 3) {
      const Judged k = judge(v, signed_bytes, t);
      check(k.check.outcome == AuthCheck::Outcome::kRefused, "replay accepted", signed_bytes);
    }
  }
  return 0;
}
