// CBBA as a robot's decision strategy (agents/strategy_cbba.h), over the in-memory bus: with
// every robot in range it ends where sequential greedy does on the costs the robots bid with;
// on line graphs and random connected radio graphs (robots hear only their neighbours) every
// robot ends on its own target, no target twice, all views the same.
#include "agents/strategy_cbba.h"

#include <gtest/gtest.h>

#include <set>

#include "alloc/greedy.h"
#include "core/rng.h"
#include "in_memory_team.h"

namespace garcia::agents {
namespace {

using testing::Team;

std::string addr(int i) {
  return "127.0.0." + std::to_string(10 + i);
}
int index_of(const std::string& a) {
  return std::stoi(a.substr(a.rfind('.') + 1)) - 10;
}

// A team of n CBBA robots on the 10 x 8 map, starts and targets drawn from `seed`.
void run_team(Team& t, int n, int m, std::uint64_t seed) {
  AgentConfig cfg;
  cfg.allocator = "cbba";
  for (int i = 0; i < n; ++i) t.add(addr(i), cfg);
  Rng rng(seed);
  std::set<std::pair<int, int>> used;
  auto cell = [&] {
    for (;;) {
      net::Cell c{static_cast<int>(rng.uniform(0, 10)), static_cast<int>(rng.uniform(0, 8))};
      if (used.insert({c.row, c.col}).second) return c;
    }
  };
  std::vector<net::Cell> starts, targets;
  for (int i = 0; i < n; ++i) starts.push_back(cell());
  for (int j = 0; j < m; ++j) targets.push_back(cell());
  t.run(3);  // beacons
  t.setup(starts, targets);
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  t.run(300, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done()) << "seed " << seed;
}

// Every robot's last view over the whole team, the same on every robot; each robot on the
// target its view gives it, none twice.
void expect_conflict_free_agreement(Team& t, int n) {
  const DecisionRecord& first = t.cores[0]->result().decisions.back();
  ASSERT_EQ(static_cast<int>(first.robots.size()), n) << "its view has every robot";
  std::set<int> taken;
  for (auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.back();
    EXPECT_EQ(d.robots, first.robots);
    EXPECT_EQ(d.assignment, first.assignment) << c->config().address;
    const int own = d.assignment.at(static_cast<std::size_t>(d.self_row));
    if (own < 0) {
      EXPECT_EQ(d.outcome, "no-target");
      continue;
    }
    EXPECT_EQ(d.outcome, "arrived") << c->config().address << ": " << d.detail;
    EXPECT_EQ(c->own_location()->cell, d.targets.at(static_cast<std::size_t>(own)));
    EXPECT_TRUE(taken.insert(own).second) << "target " << own << " twice";
  }
  EXPECT_EQ(static_cast<int>(taken.size()), std::min(n, static_cast<int>(first.targets.size())));
}

TEST(StrategyCbba, EveryoneInRangeEndsAsSequentialGreedyOnTheBidCosts) {
  for (std::uint64_t seed : {1, 2, 3}) {
    Team t;
    run_team(t, 4, 5, seed);
    expect_conflict_free_agreement(t, 4);
    // Each robot's bid costs are its own row; greedy on those rows gives the same assignment.
    const DecisionRecord& d0 = t.cores[0]->result().decisions.back();
    alloc::CostMatrix costs(4, 5);
    for (auto& c : t.cores) {
      const DecisionRecord& d = c->result().decisions.back();
      const auto& row = d.costs.at(static_cast<std::size_t>(d.self_row));
      for (int j = 0; j < 5; ++j) costs.at(d.self_row, j) = row.at(static_cast<std::size_t>(j));
    }
    alloc::GreedyAllocator greedy;
    EXPECT_EQ(greedy.solve(costs).assignment, d0.assignment) << "seed " << seed;
  }
}

TEST(StrategyCbba, ALineOfRobotsWhoHearOnlyTheirNeighboursAgreesWithoutConflict) {
  Team t;
  t.link = [](const std::string& a, const std::string& b) {
    return std::abs(index_of(a) - index_of(b)) <= 1;
  };
  run_team(t, 5, 5, 11);
  expect_conflict_free_agreement(t, 5);
}

TEST(StrategyCbba, RandomConnectedRadioGraphsAgreeWithoutConflict) {
  Rng rng(77);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 3 + static_cast<int>(rng.uniform(0, 4));
    // A random connected graph: a random spanning tree plus a few random links.
    std::set<std::pair<int, int>> edges;
    for (int i = 1; i < n; ++i) {
      const int j = static_cast<int>(rng.uniform(0, i));
      edges.insert({j, i});
    }
    for (int e = 0; e < n / 2; ++e) {
      const int a = static_cast<int>(rng.uniform(0, n)), b = static_cast<int>(rng.uniform(0, n));
      if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
    }
    Team t;
    t.link = [edges](const std::string& a, const std::string& b) {
      const int i = index_of(a), j = index_of(b);
      return edges.count({std::min(i, j), std::max(i, j)}) > 0;
    };
    run_team(t, n, n + static_cast<int>(rng.uniform(0, 2)), 100 + trial);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_conflict_free_agreement(t, n);
  }
}

TEST(StrategyCbba, RoutesAreRefusedWithWhatToDoInstead) {
  AgentConfig cfg;
  cfg.address = addr(0);
  cfg.allocator = "cbba";
  cfg.allocator_params = {{"bundle_length", "3"}};
  alloc::AllocatorRegistry registry;
  try {
    CbbaStrategy s(cfg, registry);
    FAIL() << "bundle_length 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mission that replans"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace garcia::agents
