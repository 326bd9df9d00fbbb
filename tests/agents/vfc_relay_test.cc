// Fusion-centre relays (agents/vfc_relay.h): who is a VFC, whom a robot forwards to, that each
// text is forwarded once, that neighbours age out, and on 200 random connected radio graphs
// that the rule carries every robot's message to every other robot.
#include "agents/vfc_relay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <map>
#include <set>

#include "core/rng.h"

namespace garcia::agents {
namespace {

std::string ip(int i) {
  return "10.0.0." + std::to_string(i);
}

net::Message beacon_of(int i) {
  return net::Message{ip(i), net::Beacon{}};
}

constexpr SimNanos kNow = 1'000'000'000;

TEST(VfcRelay, TheLowestAddressOfTheNeighbourhoodIsTheVfc) {
  VfcRelay r(ip(5), 10);
  EXPECT_EQ(r.vfc(kNow), ip(5)) << "alone, it is its own";
  r.heard(ip(9), kNow);
  EXPECT_EQ(r.vfc(kNow), ip(5));
  r.heard(ip(3), kNow);
  EXPECT_EQ(r.vfc(kNow), ip(3));
  EXPECT_TRUE(r.announce_due(kNow));
  EXPECT_FALSE(r.announce_due(kNow)) << "announced once per change";
  // Robot 3 moves out of range: unheard for longer than neighbour_s, it is no neighbour.
  EXPECT_EQ(r.vfc(kNow + from_seconds(10.5)), ip(5));
  EXPECT_TRUE(r.announce_due(kNow + from_seconds(10.5)));
  // Numeric order, not text order: 10.0.0.10 is above 10.0.0.9.
  VfcRelay q(ip(10), 10);
  q.heard(ip(9), kNow);
  EXPECT_EQ(q.vfc(kNow), ip(9));
}

TEST(VfcRelay, ACentreForwardsToEveryNeighbourAMemberOnlyToItsCentreAndOtherGroups) {
  // Robot 2 hears 1, 3, 4 and 6; 1 is its VFC (the lowest); 3 and 4 are in group 1 too; 6 is in
  // group 5.
  VfcRelay r(ip(2), 10);
  for (int n : {1, 3, 4, 6}) r.heard(ip(n), kNow);
  r.announced(ip(1), ip(1));
  r.announced(ip(3), ip(1));
  r.announced(ip(4), ip(1));
  r.announced(ip(6), ip(5));
  const net::Message m = beacon_of(3);
  auto to = r.forward(m, "text-a", ip(3), kNow);
  std::sort(to.begin(), to.end());
  EXPECT_EQ(to, (std::vector<std::string>{ip(1), ip(6)})) << "its VFC and the other group";
  EXPECT_TRUE(r.forward(m, "text-a", ip(4), kNow).empty()) << "forwarded once";
  // Once robot 4 names robot 2 its VFC, robot 2 is a centre: every neighbour but the source.
  r.announced(ip(4), ip(2));
  to = r.forward(m, "text-b", ip(3), kNow);
  std::sort(to.begin(), to.end());
  EXPECT_EQ(to, (std::vector<std::string>{ip(1), ip(4), ip(6)}));
  EXPECT_EQ(r.forwarded(), 5);
  // Never back to the message's own sender, even when another robot passed it on.
  to = r.forward(beacon_of(6), "text-c", ip(1), kNow);
  EXPECT_EQ(std::count(to.begin(), to.end(), ip(6)), 0);
}

// A random connected unit-disc graph of n robots on a square of side `side`.
std::vector<std::set<int>> random_graph(Rng& rng, int n, double side, double range) {
  for (;;) {
    std::vector<std::pair<double, double>> p;
    for (int i = 0; i < n; ++i) p.emplace_back(rng.uniform(0, side), rng.uniform(0, side));
    std::vector<std::set<int>> g(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const auto [ax, ay] = p[static_cast<std::size_t>(a)];
        const auto [bx, by] = p[static_cast<std::size_t>(b)];
        if (a != b && std::hypot(ax - bx, ay - by) <= range)
          g[static_cast<std::size_t>(a)].insert(b);
      }
    }
    std::set<int> seen{0};
    std::deque<int> q{0};
    while (!q.empty()) {
      for (int b : g[static_cast<std::size_t>(q.front())]) {
        if (seen.insert(b).second) q.push_back(b);
      }
      q.pop_front();
    }
    if (static_cast<int>(seen.size()) == n) return g;
  }
}

TEST(VfcRelay, EveryRobotHearsEveryRobotOnAnyConnectedGraph) {
  Rng rng(2009);
  long long direct = 0, relayed = 0, flooding = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(rng.uniform(0, 18));
    const auto g = random_graph(rng, n, 10, 3);
    // Addresses in a shuffled order, so the lowest address is anywhere in the graph.
    std::vector<int> id(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) id[static_cast<std::size_t>(i)] = 10 + i;
    for (int i = n - 1; i > 0; --i) {
      std::swap(id[static_cast<std::size_t>(i)],
                id[static_cast<std::size_t>(rng.uniform(0, i + 1))]);
    }
    std::vector<VfcRelay> relays;
    for (int i = 0; i < n; ++i) relays.emplace_back(ip(id[static_cast<std::size_t>(i)]), 100);
    std::map<std::string, int> node;
    for (int i = 0; i < n; ++i) node[ip(id[static_cast<std::size_t>(i)])] = i;
    for (int i = 0; i < n; ++i) {
      for (int b : g[static_cast<std::size_t>(i)])
        relays[static_cast<std::size_t>(i)].heard(ip(id[static_cast<std::size_t>(b)]), kNow);
    }
    for (int i = 0; i < n; ++i) {  // every announcement heard by the neighbours
      const std::string v = relays[static_cast<std::size_t>(i)].vfc(kNow);
      for (int b : g[static_cast<std::size_t>(i)])
        relays[static_cast<std::size_t>(b)].announced(ip(id[static_cast<std::size_t>(i)]), v);
    }
    for (int o = 0; o < n; ++o) {
      const net::Message m = beacon_of(id[static_cast<std::size_t>(o)]);
      const std::string text = "beacon of " + std::to_string(o);
      std::set<int> got{o};
      std::deque<std::pair<int, int>> q;  // (receiver, the robot it came from)
      for (int b : g[static_cast<std::size_t>(o)]) q.emplace_back(b, o);
      direct += static_cast<long long>(g[static_cast<std::size_t>(o)].size());
      while (!q.empty()) {
        const auto [at, via] = q.front();
        q.pop_front();
        got.insert(at);
        for (const std::string& to : relays[static_cast<std::size_t>(at)].forward(
                 m, text, ip(id[static_cast<std::size_t>(via)]), kNow)) {
          const int b = node.at(to);
          ASSERT_TRUE(g[static_cast<std::size_t>(at)].count(b)) << "forwarded to a non-neighbour";
          q.emplace_back(b, at);
          ++relayed;
        }
      }
      ASSERT_EQ(static_cast<int>(got.size()), n)
          << "trial " << trial << ": robot " << o << "'s message did not reach everyone";
      for (int i = 0; i < n; ++i)
        flooding += static_cast<long long>(g[static_cast<std::size_t>(i)].size()) - 1;
    }
  }
  std::printf("relays: %lld copies beside %lld direct; flooding would send %lld\n", relayed, direct,
              flooding);
  EXPECT_LT(relayed, flooding) << "the rule forwards less than flooding";
}

}  // namespace
}  // namespace garcia::agents
