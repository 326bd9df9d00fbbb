// Control auth through real sockets (loopback, ports 34000-34099, a distinct pair per TEST):
// an attacker with its own UDP socket and TCP client bound to the HOST's address forges
// QUIT and STOP, replays a captured BEGIN, tampers with a TAR, signs with a wrong key, and
// sends datagrams out of order inside and outside the replay window. Each has its verdict.
#include <gtest/gtest.h>

#include <variant>

#include "net/endpoint.h"
#include "net/tcp_client.h"
#include "net/udp_socket.h"
#include "net_test_util.h"

namespace garcia::net {
namespace {

using testing::poll_until;

constexpr std::uint32_t kHost = 0x7f000002;   // 127.0.0.2
constexpr std::uint32_t kRobot = 0x7f00000a;  // 127.0.0.10
const std::string kKey = "k1 000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n";
const std::string kOtherKey =
    "k1 ffeeddccbbaa99887766554433221100ffeeddccbbaa99887766554433221100\n";

const MessageTap::Options kKeep{"", true};  // counters and records, no file

AuthConfig auth(AuthMode mode, const std::string& keys = kKey) {
  return AuthConfig{mode, std::make_shared<KeyRing>(parse_key_file(keys, "test"))};
}

EndpointConfig at(const std::string& address, std::uint16_t udp, std::uint16_t tcp, AuthConfig a,
                  bool open_tcp = true) {
  EndpointConfig c;
  c.address = address;
  c.udp_port = udp;
  c.tcp_port = tcp;
  c.open_tcp = open_tcp;
  c.auth = std::move(a);
  return c;
}

// A program that binds the host's address: its own UDP socket and one-shot TCP client.
struct Attacker {
  explicit Attacker(std::uint16_t udp_port, std::uint16_t tcp) : udp(udp_port), tcp_port(tcp) {}
  void broadcast(const std::string& bytes) {
    ASSERT_EQ(udp.send_to(bytes, kHost, 0x7fffffff, udp.port()), "");
  }
  void tcp(const std::string& bytes) {
    TcpSendOutcome o = tcp_send_one_shot(kHost, kRobot, tcp_port, bytes, TcpClientOptions{});
    ASSERT_TRUE(o.connected) << o.error;
  }
  // The next datagram anyone broadcast on the port (the attacker sniffs the LAN).
  std::string sniff() {
    for (int i = 0; i < 200; ++i) {
      if (std::optional<Datagram> d = udp.receive()) return d->bytes;
      ::usleep(10'000);
    }
    return "";
  }
  UdpSocket udp;
  std::uint16_t tcp_port;
};

// Drain `robot` until it delivered `n` messages and refused `refused` in all.
std::vector<Incoming> collect(Endpoint& robot, std::size_t n, std::uint64_t refused) {
  std::vector<Incoming> got;
  poll_until(
      {&robot},
      [&](int) {
        for (Incoming& m : robot.drain(0)) got.push_back(std::move(m));
      },
      [&] { return got.size() >= n && robot.stats().auth_refused >= refused; });
  for (Incoming& m : robot.drain(0)) got.push_back(std::move(m));
  return got;
}

// The refusal codes the tap recorded at the robot, in order.
std::vector<std::string> refusals(const MessageTap& tap) {
  std::vector<std::string> codes;
  for (const TapRecord& r : tap.records()) {
    if (r.verdict == Verdict::kRefused) codes.push_back(r.reason.substr(0, r.reason.find(':')));
  }
  return codes;
}

TEST(EndpointAuthTest, ForgedQuitFromTheHostAddressStopsNobodyUnderRequire) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34000, 34001, auth(AuthMode::kRequire)), {nullptr, &tap});
  Attacker evil(34000, 34001);
  evil.broadcast("CONTROL|127.0.0.2|QUIT");  // the attack, UDP and TCP
  evil.tcp("CONTROL|127.0.0.2|QUIT");
  std::vector<Incoming> got = collect(robot, 0, 2);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"untagged", "untagged"}));
  // The real host, keyed, still commands the robot; its broadcast comes from the same address.
  Endpoint host(at("127.0.0.2", 34000, 34001, auth(AuthMode::kRequire), false));
  ASSERT_TRUE(host.broadcast(ControlQuit{}).ok);
  got = collect(robot, 1, 2);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<ControlQuit>(got[0].message.body));
  EXPECT_EQ(robot.stats().auth_verified, 1u);
}

TEST(EndpointAuthTest, WithoutAuthTheSameForgeryQuitsTheRobot) {
  Endpoint robot(at("127.0.0.10", 34002, 34003, AuthConfig{}));
  Attacker evil(34002, 34003);
  evil.tcp("CONTROL|127.0.0.2|QUIT");
  std::vector<Incoming> got = collect(robot, 1, 0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<ControlQuit>(got[0].message.body));
}

TEST(EndpointAuthTest, ForgedStopWrongKeyAndUnknownKeyAreRefused) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34004, 34005, auth(AuthMode::kRequire)), {nullptr, &tap});
  Attacker evil(34004, 34005);
  const AuthChannel to_robot{Transport::kTcp, kRobot};
  // A made-up tag, a tag under another team's key, a tag naming a key id nobody has.
  evil.tcp("CONTROL|127.0.0.2|STOP|A1:k1:0000000000000001:" + std::string(32, 'a'));
  evil.tcp(Signer(auth(AuthMode::kRequire, kOtherKey), "127.0.0.2")
               .sign("CONTROL|127.0.0.2|STOP", to_robot));
  evil.tcp(Signer(auth(AuthMode::kRequire, "k7" + kKey.substr(2)), "127.0.0.2")
               .sign("CONTROL|127.0.0.2|STOP", to_robot));
  EXPECT_TRUE(collect(robot, 0, 3).empty());
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"bad_tag", "bad_tag", "unknown_key"}));
}

TEST(EndpointAuthTest, ReplayedBeginIsRefusedOnTheSameAndOnAnotherChannel) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34006, 34007, auth(AuthMode::kRequire)), {nullptr, &tap});
  Attacker evil(34006, 34007);
  Endpoint host(at("127.0.0.2", 34006, 34007, auth(AuthMode::kRequire), false));
  ASSERT_TRUE(host.broadcast(ControlBegin{}).ok);
  const std::string captured = evil.sniff();
  ASSERT_NE(captured.find("CONTROL|127.0.0.2|BEGIN|A1:k1:"), std::string::npos) << captured;
  ASSERT_EQ(collect(robot, 1, 0).size(), 1u);  // the genuine one
  evil.broadcast(captured);                    // replayed as it was
  evil.tcp(captured);                          // and as a unicast
  EXPECT_TRUE(collect(robot, 0, 2).empty());
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"replayed", "bad_tag"}));
}

TEST(EndpointAuthTest, TamperedTarIsRefused) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34008, 34009, auth(AuthMode::kRequire)), {nullptr, &tap});
  Attacker evil(34008, 34009);
  Signer host(auth(AuthMode::kRequire), "127.0.0.2");
  std::string tar = host.sign("CONTROL|127.0.0.2|TAR|2|3|4|5|6", {Transport::kTcp, kRobot});
  std::string tampered = tar;
  tampered.replace(tampered.find("|5|6|"), 5, "|5|7|");
  evil.tcp(tampered);
  evil.tcp(tar);
  std::vector<Incoming> got = collect(robot, 1, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<ControlTar>(got[0].message.body).targets.at(1), (Cell{5, 6}));
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"bad_tag"}));
}

TEST(EndpointAuthTest, ReorderedDatagramsInsideTheWindowPassOutsideAreRefused) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34010, 34011, auth(AuthMode::kRequire)), {nullptr, &tap});
  Attacker wire(34010, 34011);  // the host's own datagrams, sent in the order a network mixed
  Signer host(auth(AuthMode::kRequire), "127.0.0.2");
  const std::uint64_t base = 1'000'000;
  for (std::uint64_t c : {base + 2, base, base + 1, base + 200, base + 73, base + 72, base + 1}) {
    wire.broadcast(host.sign_with_counter("CONTROL|127.0.0.2|STOP", {}, c));
  }
  // 200-72 = 128 is out of the 128-counter window, 200-73 the last one inside; the second
  // base+1 is below it too (too old to tell from a replay).
  std::vector<Incoming> got = collect(robot, 5, 2);
  EXPECT_EQ(got.size(), 5u);
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"too_old", "too_old"}));
  EXPECT_EQ(robot.stats().auth_verified, 5u);
}

TEST(EndpointAuthTest, SignAcceptsAndCountsUntaggedAndOffStripsTags) {
  MessageTap tap(kKeep);
  Endpoint robot(at("127.0.0.10", 34012, 34013, auth(AuthMode::kSign)), {nullptr, &tap});
  Endpoint plain(at("127.0.0.11", 34012, 34013, AuthConfig{}));
  Attacker evil(34012, 34013);
  evil.tcp("CONTROL|127.0.0.2|LOC|1|2|N");  // a thesis host: no tag
  evil.tcp("CONTROL|127.0.0.2|STOP|A1:k1:0000000000000001:" + std::string(32, 'b'));
  std::vector<Incoming> got = collect(robot, 1, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(robot.stats().auth_untagged, 1u);
  EXPECT_EQ(refusals(tap), (std::vector<std::string>{"bad_tag"}));
  // A keyed robot's tagged PREF reaches an unkeyed endpoint as a plain PREF.
  Endpoint keyed(at("127.0.0.12", 34012, 34013, auth(AuthMode::kRequire)));
  QueryPref pref;
  pref.entries = {{1.5f, "t0", 0}};
  ASSERT_TRUE(keyed.send_tcp("127.0.0.11", pref).ok);
  got = collect(plain, 1, 0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<QueryPref>(got[0].message.body), pref);
  EXPECT_EQ(plain.stats().rejected, 0u);
}

TEST(EndpointAuthTest, ChunkedTarTravelsAsTaggedPartsThatFit) {
  Endpoint robot(at("127.0.0.10", 34014, 34015, auth(AuthMode::kRequire)));
  Endpoint host(at("127.0.0.2", 34014, 34015, auth(AuthMode::kRequire)));
  ControlTar tar;
  for (int j = 0; j < 150; ++j) tar.targets.push_back({j / 10, j % 10});
  SendResult r = host.send_tcp("127.0.0.10", tar);
  ASSERT_TRUE(r.ok) << r.error;
  std::vector<Incoming> got = collect(robot, 1, 0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<ControlTar>(got[0].message.body), tar);
  EXPECT_GT(robot.stats().parts, 1u);
  EXPECT_EQ(robot.stats().auth_verified, robot.stats().parts);  // every part carried its own tag
  EXPECT_EQ(robot.stats().rejected, 0u);
}

}  // namespace
}  // namespace garcia::net
