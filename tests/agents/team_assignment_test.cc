// A whole team (RobotAgent threads, HostController, lockstep World, loopback sockets) decides,
// and each robot's chosen assignment must equal what the registry's allocator computes on the
// very matrix that robot recorded (DecisionRecord::costs): not only valid and agreed, but the
// allocator's own answer. Ports 21700-21799, addresses 127.0.<block>.x with blocks 41-60.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "alloc/registry.h"
#include "agents/robot_agent.h"
#include "agents_loopback_support.h"

namespace garcia::agents {
namespace {

using testing::LoopbackTeam;
using testing::TeamSpec;

struct Case {
  const char* allocator;
  int block;
  std::uint16_t port;
};

// Runs one decision round of `starts` x `targets` with `allocator`, then re-solves every
// robot's recorded matrix and compares.
// Returns robot 0's recorded assignment (empty if the round failed).
alloc::Assignment expect_allocator_answer(const Case& c, std::vector<net::Cell> starts,
                                          std::vector<net::Cell> targets) {
  SCOPED_TRACE(std::string(c.allocator) + " " + std::to_string(starts.size()) + "x" +
               std::to_string(targets.size()));
  TeamSpec s;
  s.block = c.block;
  s.udp_port = c.port;
  s.tcp_port = static_cast<std::uint16_t>(c.port + 1);
  s.starts = std::move(starts);
  s.targets = std::move(targets);
  s.agent.allocator = c.allocator;
  s.agent.beacon_min_s = 0.5;
  s.agent.beacon_max_s = 1.5;
  s.agent.answer_timeout_s = 10;
  LoopbackTeam team(s);
  const bool finished = team.run_round(120);
  EXPECT_TRUE(finished) << "the round did not finish";
  if (!finished) return {};
  const int n = static_cast<int>(s.starts.size()), m = static_cast<int>(s.targets.size());
  alloc::AllocatorRegistry registry;
  std::vector<int> own;
  for (int i = 0; i < n; ++i) {
    const AgentResult r = team.agents()[static_cast<std::size_t>(i)]->result();
    EXPECT_EQ(r.decisions.size(), 1u) << "robot " << i;
    if (r.decisions.size() != 1u) return {};
    const DecisionRecord& d = r.decisions[0];
    EXPECT_EQ(d.allocator, c.allocator);
    EXPECT_EQ(static_cast<int>(d.robots.size()), n) << "robot " << i;
    EXPECT_EQ(static_cast<int>(d.costs.size()), n) << "robot " << i;
    if (static_cast<int>(d.costs.size()) != n || static_cast<int>(d.robots.size()) != n) return {};
    const alloc::CostMatrix costs = alloc::CostMatrix::from_rows(d.costs);
    EXPECT_EQ(costs.cols(), m);
    const alloc::Solution again = registry.make(c.allocator)->solve(costs);
    EXPECT_EQ(d.assignment, again.assignment) << "robot " << i << " chose another assignment "
                                              << "than " << c.allocator << " on its own matrix";
    EXPECT_TRUE(d.self_row >= 0 && d.self_row < n) << d.self_row;
    if (d.self_row < 0 || d.self_row >= n) return {};
    EXPECT_EQ(d.own_target, again.assignment[static_cast<std::size_t>(d.self_row)])
        << "robot " << i << " drove to another target than its row's";
    EXPECT_EQ(d.robots[static_cast<std::size_t>(d.self_row)], team.robot_address(i));
    own.push_back(d.own_target);
  }
  // Everyone's own target together is the allocator's whole answer, row for row.
  const DecisionRecord d0 = team.agents()[0]->result().decisions[0];
  for (int i = 0; i < n; ++i) {
    const DecisionRecord di = team.agents()[static_cast<std::size_t>(i)]->result().decisions[0];
    EXPECT_EQ(own[static_cast<std::size_t>(i)],
              d0.assignment[static_cast<std::size_t>(di.self_row)]);
  }
  return d0.assignment;
}

// The thesis's Figure 24 layout: three robots, four targets.
const std::vector<net::Cell> kStarts3 = {{9, 0}, {9, 3}, {9, 6}};
const std::vector<net::Cell> kTargets4 = {{3, 0}, {5, 3}, {2, 6}, {0, 7}};
// Five robots, three targets.
const std::vector<net::Cell> kStarts5 = {{9, 0}, {9, 2}, {9, 4}, {9, 6}, {6, 7}};
const std::vector<net::Cell> kTargets3 = {{3, 0}, {4, 4}, {2, 7}};

TEST(TeamAssignment, HungarianIsTheAllocatorsOwnAnswer) {
  expect_allocator_answer({"hungarian", 41, 21700}, kStarts3, kTargets4);
  expect_allocator_answer({"hungarian", 42, 21702}, kStarts5, kTargets3);
}

TEST(TeamAssignment, ColumnDecidedCorrectedIsTheAllocatorsOwnAnswer) {
  expect_allocator_answer({"column-decided-corrected", 43, 21710}, kStarts3, kTargets4);
  expect_allocator_answer({"column-decided-corrected", 44, 21712}, kStarts5, kTargets3);
}

TEST(TeamAssignment, GreedyIsTheAllocatorsOwnAnswer) {
  expect_allocator_answer({"greedy", 45, 21720}, kStarts3, kTargets4);
  expect_allocator_answer({"greedy", 46, 21722}, kStarts5, kTargets3);
}

// A layout where greedy and the optimum part: robot 1 is 1 cell from target 0 and robot 0 is 2,
// target 1 is 2 cells from robot 1 and 5 from robot 0. Greedy takes the 1-cell pair first
// (total 6); the optimum is 2 + 2. So a team that ran the wrong solver is caught here.
TEST(TeamAssignment, GreedyAndHungarianPartWhereTheyShould) {
  const std::vector<net::Cell> starts = {{5, 0}, {5, 3}};
  const std::vector<net::Cell> targets = {{5, 2}, {5, 5}};
  EXPECT_EQ(expect_allocator_answer({"hungarian", 47, 21730}, starts, targets),
            (alloc::Assignment{0, 1}));
  EXPECT_EQ(expect_allocator_answer({"greedy", 48, 21732}, starts, targets),
            (alloc::Assignment{1, 0}));
}

}  // namespace
}  // namespace garcia::agents
