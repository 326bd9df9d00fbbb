// Tests of src/net/fault.*: seeded, timing-independent drops, delays and duplicates, per
// direction, and their effect through real endpoints. Ports: 20600-20699.
#include "net/fault.h"

#include <gtest/gtest.h>

#include "net/endpoint.h"
#include "net_test_util.h"

namespace garcia::net {
namespace {

using testing::loopback_config;
using testing::poll_until;

TEST(FaultInjector, DecisionsArePureFunctionsOfTheirInputs) {
  FaultConfig c;
  c.seed = 99;
  c.all.udp_drop = 0.3;
  c.all.delay_jitter_s = 0.2;
  FaultInjector f(c), g(c);
  int drops = 0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    FaultDecision a = f.decide(1, 2, Transport::kUdp, k, 0);
    FaultDecision b = g.decide(1, 2, Transport::kUdp, k, 0);
    ASSERT_EQ(a.drop, b.drop);
    ASSERT_EQ(a.delay, b.delay);
    drops += a.drop;
    if (!a.drop) {
      EXPECT_GE(a.delay, 0);
      EXPECT_LT(a.delay, from_seconds(0.2));
    }
  }
  EXPECT_NEAR(drops / 20000.0, 0.3, 0.02);
  for (std::uint64_t k = 0; k < 1000; ++k) {
    EXPECT_FALSE(f.decide(1, 2, Transport::kTcp, k, 0).drop) << "tcp_drop is 0";
  }
}

// A loss burst drops only in its window, at its rate, on top of the link rule, and the same
// seed gives the same drops.
TEST(FaultInjector, LossBurstDropsOnlyInItsWindowOnTopOfTheRule) {
  FaultConfig c;
  c.seed = 7;
  c.all.udp_drop = 0.2;
  c.bursts.push_back({from_seconds(10), from_seconds(15), 0.5});
  FaultInjector f(c), g(c);
  EXPECT_TRUE(f.active());
  FaultConfig rule_only = c;
  rule_only.bursts.clear();
  FaultInjector base(rule_only);
  int before = 0, inside = 0, after = 0, extra = 0;
  const int n = 20000;
  for (std::uint64_t k = 0; k < n; ++k) {
    const bool b = f.decide(1, 2, Transport::kUdp, k, from_seconds(9.999)).drop;
    const bool in = f.decide(1, 2, Transport::kUdp, k, from_seconds(10)).drop;
    const bool a = f.decide(1, 2, Transport::kUdp, k, from_seconds(15)).drop;
    ASSERT_EQ(in, g.decide(1, 2, Transport::kUdp, k, from_seconds(10)).drop);
    // Outside the window the rule alone decides; inside, every rule drop stays a drop.
    ASSERT_EQ(b, base.decide(1, 2, Transport::kUdp, k, from_seconds(9.999)).drop);
    ASSERT_EQ(a, base.decide(1, 2, Transport::kUdp, k, from_seconds(15)).drop);
    if (b) ASSERT_TRUE(in);
    before += b;
    inside += in;
    after += a;
    extra += in && !b;
  }
  EXPECT_NEAR(before / double(n), 0.2, 0.02);
  EXPECT_NEAR(after / double(n), 0.2, 0.02);
  EXPECT_NEAR(inside / double(n), 1 - 0.8 * 0.5, 0.02);  // 1 - (1 - 0.2)(1 - 0.5)
  EXPECT_NEAR(extra / double(n), 0.8 * 0.5, 0.02);
  // TCP messages too, with no rule at all.
  FaultConfig tcp;
  tcp.bursts.push_back({0, from_seconds(1), 0.5});
  FaultInjector t(tcp);
  int tcp_drops = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    tcp_drops += t.decide(3, 4, Transport::kTcp, k, from_seconds(0.5)).drop;
    ASSERT_FALSE(t.decide(3, 4, Transport::kTcp, k, from_seconds(1)).drop);
  }
  EXPECT_NEAR(tcp_drops / double(n), 0.5, 0.02);
  FaultConfig bad;
  bad.bursts.push_back({0, from_seconds(1), 1.5});
  EXPECT_THROW(FaultInjector{bad}, std::invalid_argument);
  bad.bursts = {{from_seconds(2), from_seconds(1), 0.5}};
  EXPECT_THROW(FaultInjector{bad}, std::invalid_argument);
  FaultConfig empty_window;
  empty_window.bursts.push_back({from_seconds(1), from_seconds(1), 0.5});
  EXPECT_FALSE(FaultInjector(empty_window).active());
}

TEST(FaultInjector, PerDirectionRulesAndValidation) {
  FaultConfig c;
  c.links.push_back({"10.0.0.1", "10.0.0.2", FaultRule{1.0, 1.0, 0, 0, 0}});
  FaultInjector f(c);
  EXPECT_TRUE(f.active());
  for (std::uint64_t k = 0; k < 100; ++k) {
    EXPECT_TRUE(f.decide(0x0a000001, 0x0a000002, Transport::kTcp, k, 0).drop);
    EXPECT_FALSE(f.decide(0x0a000002, 0x0a000001, Transport::kTcp, k, 0).drop);
  }
  FaultConfig bad;
  bad.all.tcp_drop = -0.1;
  EXPECT_THROW(FaultInjector{bad}, std::invalid_argument);
  bad = {};
  bad.links.push_back({"robot", "*", {}});
  EXPECT_THROW(FaultInjector{bad}, std::invalid_argument);
  bad = {};
  bad.all.delay_s = -1;
  EXPECT_THROW(FaultInjector{bad}, std::invalid_argument);
  EXPECT_FALSE(FaultInjector(FaultConfig{}).active());
}

// Sends n datagrams from robot 0 to robot 1 with 30% UDP loss at the receiver; returns the
// rounds that got through.
std::vector<int> lossy_run(std::uint16_t port, std::uint64_t seed, int n, EndpointStats* stats) {
  Endpoint s(loopback_config(0, port, static_cast<std::uint16_t>(port + 1)));
  EndpointConfig rc = loopback_config(1, port, static_cast<std::uint16_t>(port + 1));
  rc.faults.seed = seed;
  rc.faults.all.udp_drop = 0.3;
  Endpoint r(rc);
  std::vector<int> delivered;
  int sent = 0;
  while (sent < n) {
    for (int k = 0; k < 100 && sent < n; ++k, ++sent) {
      EXPECT_TRUE(s.broadcast(QueryBid{sent, -1, 0}).ok);
    }
    bool ok = poll_until(
        {&s, &r},
        [&](int i) {
          if (i == 0) s.drain(0);
          if (i == 1) {
            for (const Incoming& m : r.drain(0))
              delivered.push_back(std::get<QueryBid>(m.message.body).round);
          }
        },
        [&] { return r.stats().received + r.stats().dropped == static_cast<std::uint64_t>(sent); });
    EXPECT_TRUE(ok) << "datagrams lost by the kernel";
    if (!ok) break;
  }
  *stats = r.stats();
  return delivered;
}

TEST(FaultEndpoint, ThirtyPercentUdpLossIsThirtyPercentAndReproducible) {
  constexpr int kN = 10000;
  EndpointStats a{}, b{}, c{};
  std::vector<int> first = lossy_run(20600, 42, kN, &a);
  std::vector<int> again = lossy_run(20610, 42, kN, &b);
  std::vector<int> other = lossy_run(20620, 43, kN, &c);
  EXPECT_GE(a.dropped, 2700u);
  EXPECT_LE(a.dropped, 3300u);
  EXPECT_EQ(a.dropped + a.received, static_cast<std::uint64_t>(kN));
  EXPECT_EQ(first, again) << "same seed, same datagrams lost";
  EXPECT_NE(first, other) << "another seed loses other datagrams";
  EXPECT_GE(c.dropped, 2700u);
  EXPECT_LE(c.dropped, 3300u);
}

TEST(FaultEndpoint, DirectionalTcpDropAndDuplication) {
  EndpointConfig ca = loopback_config(0, 20630, 20631);
  ca.faults.all.duplicate = 1.0;  // a receives everything twice
  EndpointConfig cb = loopback_config(1, 20630, 20631);
  cb.faults.links.push_back({"127.0.0.10", "127.0.0.11", FaultRule{0, 1.0, 0, 0, 0}});
  Endpoint a(ca), b(cb);
  ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhere{}).ok);
  ASSERT_TRUE(b.send_tcp("127.0.0.10", QueryWhat{}).ok);
  std::vector<Incoming> at_a;
  ASSERT_TRUE(poll_until(
      {&a, &b},
      [&](int i) {
        if (i == 0) {
          for (auto& m : a.drain(0)) at_a.push_back(m);
        } else {
          EXPECT_TRUE(b.drain(0).empty());
        }
      },
      [&] { return at_a.size() == 2 && b.stats().dropped == 1; }));
  EXPECT_FALSE(at_a[0].duplicate);
  EXPECT_TRUE(at_a[1].duplicate);
  EXPECT_EQ(at_a[0].message, at_a[1].message);
  EXPECT_EQ(b.stats().received, 0u);
}

}  // namespace
}  // namespace garcia::net
