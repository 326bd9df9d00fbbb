// net/auth.h, net/key_file.h, net/replay_window.h without sockets: the key file's format and
// errors, HKDF through libcrypto against RFC 5869, the tag's syntax, and every verdict of the
// verifier (verified, untagged, unknown key, bad tag, replayed, too old).
#include "net/auth.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "net/codec.h"

namespace garcia::net {
namespace {

const std::string kKeyA = "k1 000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n";
const std::string kKeyB = "k1 ffeeddccbbaa99887766554433221100ffeeddccbbaa99887766554433221100\n";

AuthConfig config(AuthMode mode, const std::string& text) {
  return AuthConfig{mode, std::make_shared<KeyRing>(parse_key_file(text, "test"))};
}

std::string error_of(const std::string& text) {
  try {
    parse_key_file(text, "keys.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(KeyFileTest, ParsesIdsSecretsCommentsAndKeepsTheFirstAsSigning) {
  KeyRing r = parse_key_file(
      "# team keys\n\n" + kKeyB + "old 00112233445566778899aabbccddeeff  # retiring\n", "t");
  ASSERT_EQ(r.keys.size(), 2u);
  EXPECT_EQ(r.signing().id, "k1");
  EXPECT_EQ(r.signing().secret.size(), 32u);
  EXPECT_EQ(r.signing().secret[0], 0xff);
  ASSERT_NE(r.find("old"), nullptr);
  EXPECT_EQ(r.find("old")->secret.size(), 16u);
  EXPECT_EQ(r.find("new"), nullptr);
}

TEST(KeyFileTest, BadLinesNameTheLineAndTheFix) {
  EXPECT_NE(error_of("").find("holds no key"), std::string::npos);
  EXPECT_NE(error_of("# only\n").find("openssl rand -hex 32"), std::string::npos);
  EXPECT_NE(error_of("k1\n").find("line 1: expected '<id> <hex secret>'"), std::string::npos);
  EXPECT_NE(error_of("\nk1 abc\n").find("line 2: key k1: odd number"), std::string::npos);
  EXPECT_NE(error_of("k1 zz112233445566778899aabbccddeeff\n").find("not hexadecimal"),
            std::string::npos);
  EXPECT_NE(error_of("k1 0011\n").find("secret of 2 bytes; use 16..64"), std::string::npos);
  EXPECT_NE(error_of("k:1 00112233445566778899aabbccddeeff\n").find("key id 'k:1'"),
            std::string::npos);
  EXPECT_NE(error_of(kKeyA + kKeyA).find("line 2: key id k1 listed twice"), std::string::npos);
  EXPECT_NE(error_of("k1 00112233445566778899aabbccddeeff extra\n").find("more than two words"),
            std::string::npos);
  EXPECT_THROW(load_key_file("no/such/key/file"), std::invalid_argument);
}

TEST(AuthCryptoTest, HkdfMatchesRfc5869TestCase1) {
  Bytes ikm(22, 0x0b);
  std::string salt, info;
  for (int i = 0; i <= 0x0c; ++i) salt += static_cast<char>(i);
  for (int i = 0xf0; i <= 0xf9; ++i) info += static_cast<char>(i);
  Bytes okm = hkdf_sha256(ikm, salt, info, 42);
  const std::uint8_t want[42] = {0x3c, 0xb2, 0x5f, 0x25, 0xfa, 0xac, 0xd5, 0x7a, 0x90, 0x43, 0x4f,
                                 0x64, 0xd0, 0x36, 0x2f, 0x2a, 0x2d, 0x2d, 0x0a, 0x90, 0xcf, 0x1a,
                                 0x5a, 0x4c, 0x5d, 0xb0, 0x2d, 0x56, 0xec, 0xc4, 0xc5, 0xbf, 0x34,
                                 0x00, 0x72, 0x08, 0xd5, 0xb8, 0x87, 0x18, 0x58, 0x65};
  ASSERT_EQ(okm.size(), 42u);
  EXPECT_TRUE(equal_constant_time(okm.data(), want, 42));
}

TEST(AuthCryptoTest, SenderKeysDifferPerSenderAndPerKeyId) {
  KeyRing r = parse_key_file(
      kKeyA + "k2 000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n", "t");
  EXPECT_NE(derive_sender_key(r.keys[0], "127.0.0.10"), derive_sender_key(r.keys[0], "127.0.0.11"));
  EXPECT_NE(derive_sender_key(r.keys[0], "127.0.0.10"), derive_sender_key(r.keys[1], "127.0.0.10"));
  EXPECT_EQ(derive_sender_key(r.keys[0], "127.0.0.10"), derive_sender_key(r.keys[0], "127.0.0.10"));
}

TEST(ReplayWindowTest, AcceptsReorderingInsideRefusesRepeatsAndTheTooOld) {
  using V = ReplayWindow::Verdict;
  ReplayWindow w;
  EXPECT_EQ(w.accept(1000), V::kFresh);
  EXPECT_EQ(w.accept(1002), V::kFresh);
  EXPECT_EQ(w.accept(1001), V::kFresh);  // late, inside: accepted once
  EXPECT_EQ(w.accept(1001), V::kReplayed);
  EXPECT_EQ(w.accept(1002), V::kReplayed);
  EXPECT_EQ(w.accept(1002 + 127), V::kFresh);  // 1002 is now the window's lowest counter
  EXPECT_EQ(w.accept(1002), V::kReplayed);
  EXPECT_EQ(w.accept(1001), V::kTooOld);
  EXPECT_EQ(w.accept(1003), V::kFresh);  // never seen, still inside
  EXPECT_EQ(w.accept(5000), V::kFresh);  // a jump clears the bitmap
  EXPECT_EQ(w.accept(5000 - 128), V::kTooOld);
  EXPECT_EQ(w.accept(5000 - 127), V::kFresh);
  EXPECT_EQ(w.check(5000), V::kReplayed);
  EXPECT_EQ(w.highest(), 5000u);
}

TEST(AuthTagTest, SplitFindsOnlyAWellFormedTrailingTag) {
  Signer s(config(AuthMode::kRequire, kKeyA), "127.0.0.2");
  const std::string tagged = s.sign_with_counter("CONTROL|127.0.0.2|BEGIN", {}, 0x1234);
  EXPECT_EQ(tagged.size(), std::string("CONTROL|127.0.0.2|BEGIN").size() + s.overhead());
  EXPECT_EQ(tagged.substr(0, 47), "CONTROL|127.0.0.2|BEGIN|A1:k1:0000000000001234:");
  SplitMessage m = split_tag(tagged);
  ASSERT_TRUE(m.tag);
  EXPECT_EQ(m.message, "CONTROL|127.0.0.2|BEGIN");
  EXPECT_EQ(m.tag->key_id, "k1");
  EXPECT_EQ(m.tag->counter, 0x1234u);
  // Not tags: stay in the message for the codec to reject.
  for (std::string bad :
       {std::string("CONTROL|127.0.0.2|BEGIN|A1:k1:12:ab"), tagged.substr(0, tagged.size() - 1),
        "CONTROL|127.0.0.2|BEGIN|A1:k:1:0000000000001234:" + std::string(32, 'a'),
        "CONTROL|127.0.0.2|BEGIN|A1:k1:0000000000001234:" + std::string(32, 'A')}) {
    SplitMessage b = split_tag(bad);
    EXPECT_FALSE(b.tag) << bad;
    EXPECT_EQ(b.message, bad);
    EXPECT_FALSE(parse_message(b.message).ok()) << bad;
  }
  // Thesis endpoints ignore the field; so do we, after a NUL.
  const std::string after_nul = tagged + std::string(1, '\0') + "junk";
  EXPECT_TRUE(split_tag(after_nul).tag);
}

TEST(AuthVerifierTest, EveryVerdict) {
  using O = AuthCheck::Outcome;
  Signer host(config(AuthMode::kRequire, kKeyA), "127.0.0.2");
  Verifier v(config(AuthMode::kRequire, kKeyA));
  const std::uint32_t sender = 0x7f000002;
  const AuthChannel tcp{Transport::kTcp, 0x7f00000a};
  auto check = [&](const std::string& bytes, const AuthChannel& ch) {
    SplitMessage s = split_tag(bytes);
    ParseResult r = parse_message(s.message);
    EXPECT_TRUE(r.ok()) << bytes;
    return v.check(s, r.message, sender, ch);
  };
  const std::string quit = host.sign("CONTROL|127.0.0.2|QUIT", tcp);
  EXPECT_EQ(check(quit, tcp).outcome, O::kVerified);
  EXPECT_EQ(check(quit, tcp).code, "replayed");
  EXPECT_EQ(check(host.sign("CONTROL|127.0.0.2|STOP", tcp), tcp).outcome, O::kVerified);
  // The same message to another robot or as a broadcast: the channel is in the tag.
  EXPECT_EQ(check(host.sign("CONTROL|127.0.0.2|STOP", tcp), {Transport::kUdp, 0}).code, "bad_tag");
  EXPECT_EQ(check(host.sign("CONTROL|127.0.0.2|STOP", tcp), {Transport::kTcp, 0x7f00000b}).code,
            "bad_tag");
  EXPECT_EQ(check("CONTROL|127.0.0.2|QUIT", tcp).code, "untagged");
  EXPECT_EQ(check("Q|127.0.0.2|WHERE", tcp).outcome, O::kNotNeeded);
  std::string tampered = host.sign("CONTROL|127.0.0.2|TAR|1|3|4", tcp);
  tampered[26] = '5';  // target (3, 4) becomes (3, 5)
  EXPECT_EQ(check(tampered, tcp).code, "bad_tag");
  Signer other(config(AuthMode::kRequire, kKeyB), "127.0.0.2");
  EXPECT_EQ(check(other.sign("CONTROL|127.0.0.2|QUIT", tcp), tcp).code, "bad_tag");
  Signer rotated(config(AuthMode::kRequire, "k9 " + kKeyA.substr(3)), "127.0.0.2");
  EXPECT_EQ(check(rotated.sign("CONTROL|127.0.0.2|QUIT", tcp), tcp).code, "unknown_key");
  // A spoofed field 1: the key is derived from the sender named, so another robot's key fails.
  Signer robot(config(AuthMode::kRequire, kKeyA), "127.0.0.10");
  EXPECT_EQ(check(robot.sign("CONTROL|127.0.0.2|QUIT", tcp), tcp).code, "bad_tag");
  EXPECT_EQ(check(host.sign_with_counter("CONTROL|127.0.0.2|BEGIN", tcp, 5), tcp).code, "too_old");

  Verifier sign(config(AuthMode::kSign, kKeyA));
  SplitMessage s = split_tag("CONTROL|127.0.0.2|QUIT");
  EXPECT_EQ(sign.check(s, parse_message(s.message).message, sender, tcp).outcome, O::kUntagged);
  Verifier off(AuthConfig{});
  const std::string tagged_quit = other.sign("CONTROL|127.0.0.2|QUIT", tcp);  // outlives `s`
  s = split_tag(tagged_quit);
  EXPECT_EQ(off.check(s, parse_message(s.message).message, sender, tcp).outcome, O::kNotNeeded);
  EXPECT_THROW(Verifier(AuthConfig{AuthMode::kSign, nullptr}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::net
