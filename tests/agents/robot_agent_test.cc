// RobotAgent and HostController over real loopback sockets, with the real lockstep gate and
// real MuJoCo physics. Ports 21000-21099 (each TEST its own pair), addresses 127.0.<block>.x.
#include "agents/robot_agent.h"

#include <gtest/gtest.h>

#include <set>

#include "alloc/cost_matrix.h"
#include "agents_loopback_support.h"

namespace garcia::agents {
namespace {

using testing::LoopbackTeam;
using testing::TeamSpec;

AgentConfig fast_agent(const std::string& allocator) {
  AgentConfig a;
  a.allocator = allocator;
  a.beacon_min_s = 0.5;
  a.beacon_max_s = 1.5;
  a.answer_timeout_s = 10;
  return a;
}

// Every robot derived the same assignment from the same matrix, and the robots that got a
// target are in its cell: by their own odometry (their LOC) and by the World's ground truth.
void expect_same_assignment_and_arrival(LoopbackTeam& team, int robots, int targets) {
  std::vector<AgentResult> results;
  for (auto& a : team.agents()) results.push_back(a->result());
  ASSERT_EQ(static_cast<int>(results.size()), robots);
  const DecisionRecord& first = results[0].decisions.at(0);
  ASSERT_EQ(static_cast<int>(first.robots.size()), robots);
  EXPECT_TRUE(alloc::is_valid(first.assignment, robots, targets))
      << alloc::validity_problem(first.assignment, robots, targets);
  std::set<int> taken;
  int with_target = 0;
  for (int i = 0; i < robots; ++i) {
    const DecisionRecord& d = results[static_cast<size_t>(i)].decisions.at(0);
    EXPECT_EQ(d.robots, first.robots);
    EXPECT_EQ(d.costs, first.costs);
    EXPECT_EQ(d.assignment, first.assignment);
    EXPECT_TRUE(d.excluded.empty());
    if (d.own_target < 0) {
      EXPECT_EQ(d.outcome, "no-target");
      continue;
    }
    ++with_target;
    EXPECT_TRUE(taken.insert(d.own_target).second);
    EXPECT_EQ(d.outcome, "arrived") << d.detail;
    const net::Cell want = d.targets.at(static_cast<size_t>(d.own_target));
    EXPECT_EQ(results[static_cast<size_t>(i)].final_cell, want);
    Pose2 truth = team.world().true_pose(i);
    Cell c = team.world().grid().cell_of(truth.x, truth.y);
    EXPECT_EQ(c.row, want.row) << "robot " << i << " truly in row " << c.row;
    EXPECT_EQ(c.col, want.col) << "robot " << i << " truly in col " << c.col;
  }
  EXPECT_EQ(with_target, std::min(robots, targets));
}

TEST(RobotAgentLoopback, ThreeRobotsFourTargets) {
  TeamSpec s;
  s.block = 1;
  s.udp_port = 21000;
  s.tcp_port = 21001;
  s.starts = {{9, 0}, {9, 3}, {9, 6}};
  s.targets = {{3, 0}, {5, 3}, {2, 6}, {0, 7}};
  s.agent = fast_agent("column-decided-corrected");
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  expect_same_assignment_and_arrival(team, 3, 4);
  // The host tracked the robots' new cells from their beacons.
  team.world().run_for(3);
  HostCore host = team.host().snapshot();
  ASSERT_EQ(host.robots().size(), 3u);
  for (const auto& r : host.robots()) {
    bool at_target = false;
    for (const auto& t : s.targets) at_target = at_target || r.cell == t;
    EXPECT_TRUE(at_target) << r.address << " at " << r.cell.row << "-" << r.cell.col;
  }
  // QUIT ends every agent thread, not the process.
  team.quit_all();
  ASSERT_TRUE(team.run_until_finished(10));
  for (auto& a : team.agents()) EXPECT_TRUE(a->result().quit);
}

TEST(RobotAgentLoopback, FiveRobotsThreeTargets) {
  TeamSpec s;
  s.block = 2;
  s.udp_port = 21010;
  s.tcp_port = 21011;
  s.starts = {{9, 0}, {9, 2}, {9, 4}, {9, 6}, {6, 7}};
  s.targets = {{3, 0}, {4, 4}, {2, 7}};
  s.agent = fast_agent("column-decided-corrected");
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  expect_same_assignment_and_arrival(team, 5, 3);
}

TEST(RobotAgentLoopback, FiveRobotsThreeTargetsAuctionOverBidRounds) {
  TeamSpec s;
  s.block = 3;
  s.udp_port = 21020;
  s.tcp_port = 21021;
  s.starts = {{9, 0}, {9, 2}, {9, 4}, {9, 6}, {6, 7}};
  s.targets = {{3, 0}, {4, 4}, {2, 7}};
  s.agent = fast_agent("auction");
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  expect_same_assignment_and_arrival(team, 5, 3);
  const DecisionRecord d = team.agents()[0]->result().decisions.at(0);
  EXPECT_TRUE(d.distributed);
  EXPECT_GT(d.rounds, 0);
}

TEST(RobotAgentLoopback, TwentyPercentUdpLossStillCompletes) {
  TeamSpec s;
  s.block = 4;
  s.udp_port = 21030;
  s.tcp_port = 21031;
  s.starts = {{9, 0}, {9, 2}, {9, 4}, {9, 6}};
  s.targets = {{4, 0}, {3, 2}, {5, 4}, {2, 6}};
  s.agent = fast_agent("column-decided-corrected");
  s.agent.expected_robots = 4;  // a lost beacon must not shrink the team
  s.udp_drop = 0.2;
  s.control_over_tcp_too = true;
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  expect_same_assignment_and_arrival(team, 4, 4);
  std::uint64_t dropped = 0;
  for (auto& a : team.agents()) dropped += a->endpoint_stats().dropped;
  EXPECT_GT(dropped, 0u) << "the fault injector dropped beacons";
}

TEST(RobotAgentLoopback, RobotThatNeverAnswersWhatIsExcluded) {
  TeamSpec s;
  s.block = 5;
  s.udp_port = 21040;
  s.tcp_port = 21041;
  s.starts = {{9, 0}, {9, 3}, {9, 6}};
  s.targets = {{3, 0}, {5, 3}, {2, 6}};
  s.agent = fast_agent("hungarian");
  s.agent.answer_timeout_s = 4;
  s.silent = {"127.0.5.99"};
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  for (auto& a : team.agents()) {
    AgentResult r = a->result();
    const DecisionRecord& d = r.decisions.at(0);
    ASSERT_EQ(d.excluded.size(), 1u) << r.address;
    EXPECT_EQ(d.excluded[0].address, "127.0.5.99");
    EXPECT_EQ(d.excluded[0].reason, "no PREF answer");
    EXPECT_GE(d.decided_s - d.prefs_sent_s, 4.0 - 1e-9);
    EXPECT_EQ(d.robots.size(), 3u);
    EXPECT_EQ(d.outcome, "arrived") << d.detail;
  }
}

// An allocator that throws inside solve(), as a buggy plugin or a broken matrix would.
class ThrowingAllocator final : public alloc::Allocator {
 public:
  alloc::Solution solve(const alloc::CostMatrix&) override {
    throw std::runtime_error("test allocator refuses to solve");
  }
};

TEST(RobotAgentLoopback, AnAllocatorThatThrowsEndsEachRoundWithARecordedFailure) {
  TeamSpec s;
  s.block = 7;
  s.udp_port = 21050;
  s.tcp_port = 21051;
  s.starts = {{9, 0}, {9, 3}, {9, 6}};
  s.targets = {{3, 0}, {5, 3}, {2, 6}};
  s.agent = fast_agent("throws");
  s.registry_setup = [](alloc::AllocatorRegistry& r) {
    r.add("throws", "throws in solve()", [](const alloc::Params&) {
      return std::make_unique<ThrowingAllocator>();
    });
  };
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120));
  for (auto& a : team.agents()) {
    const AgentResult r = a->result();
    ASSERT_EQ(r.decisions.size(), 1u) << r.address;
    EXPECT_EQ(r.decisions[0].outcome, "failed");
    EXPECT_EQ(r.decisions[0].detail, "test allocator refuses to solve");
    EXPECT_TRUE(r.decisions[0].behaviours.empty()) << "a failed round moves nothing";
    EXPECT_EQ(a->failures(), 1u);
    EXPECT_FALSE(a->finished()) << "the thread survived the exception";
  }
  // The robots still answer: QUIT reaches every thread and ends it.
  team.quit_all();
  ASSERT_TRUE(team.run_until_finished(10));
  for (auto& a : team.agents()) EXPECT_TRUE(a->result().quit);
}

}  // namespace
}  // namespace garcia::agents
