// EndpointConfig::allow_control (--allow-hosts): CONTROL from elsewhere is logged and ignored,
// whatever field 1 claims; other messages pass. Loopback, ports 24000-24019.
#include <gtest/gtest.h>

#include <variant>

#include "net/allow_list.h"
#include "net/endpoint.h"
#include "net_test_util.h"

namespace garcia::net {
namespace {

using testing::poll_until;

EndpointConfig config_at(const std::string& address, std::uint16_t udp, std::uint16_t tcp) {
  EndpointConfig c;
  c.address = address;
  c.udp_port = udp;
  c.tcp_port = tcp;
  return c;
}

// Drain `robot` until `n` messages arrived or the endpoint counted `refused` refusals.
std::vector<Incoming> collect(Endpoint& robot, std::size_t n, std::uint64_t refused) {
  std::vector<Incoming> got;
  poll_until(
      {&robot},
      [&](int) {
        for (Incoming& m : robot.drain(0)) got.push_back(std::move(m));
      },
      [&] { return got.size() >= n && robot.stats().refused >= refused; });
  for (Incoming& m : robot.drain(0)) got.push_back(std::move(m));  // nothing more expected
  return got;
}

TEST(EndpointAllowTest, ControlFromOutsideTheListIsRefusedEvenWhenFieldOneLies) {
  EndpointConfig rc = config_at("127.0.0.10", 24000, 24001);
  rc.allow_control = AllowList::parse("127.0.0.2/32");
  Endpoint robot(rc);
  Endpoint host(config_at("127.0.0.2", 24000, 24001));
  Endpoint stray(config_at("127.0.0.66", 24000, 24001));

  ASSERT_TRUE(stray.broadcast(ControlQuit{}).ok);
  ASSERT_TRUE(stray.send_tcp("127.0.0.10", ControlStop{}).ok);
  // Spoofed: field 1 names the allowed host, the socket source is the stray's.
  ASSERT_TRUE(stray.send_tcp_raw("127.0.0.10", 24001, "CONTROL|127.0.0.2|QUIT").ok);
  ASSERT_TRUE(stray.broadcast_raw("CONTROL|127.0.0.2|QUIT").ok);
  // Not CONTROL: a stray may still ask WHERE.
  ASSERT_TRUE(stray.send_tcp("127.0.0.10", QueryWhere{}).ok);
  std::vector<Incoming> got = collect(robot, 1, 4);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<QueryWhere>(got[0].message.body));
  EXPECT_EQ(robot.stats().refused, 4u);

  ASSERT_TRUE(host.send_tcp("127.0.0.10", ControlQuit{}).ok);
  got = collect(robot, 1, 4);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<ControlQuit>(got[0].message.body));
  EXPECT_EQ(got[0].message.sender, "127.0.0.2");
}

TEST(EndpointAllowTest, DefaultAcceptsControlFromAnyone) {
  Endpoint robot(config_at("127.0.0.10", 24010, 24011));
  Endpoint other(config_at("127.0.0.77", 24010, 24011));
  ASSERT_TRUE(other.send_tcp("127.0.0.10", ControlBegin{}).ok);
  const std::vector<Incoming> got = collect(robot, 1, 0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<ControlBegin>(got[0].message.body));
  EXPECT_EQ(robot.stats().refused, 0u);
}

}  // namespace
}  // namespace garcia::net
