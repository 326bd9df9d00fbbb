// The strategy registry (src/agents/strategy_registry.*): a decision algorithm defined only in
// this file is registered at run time and a whole team runs it over real loopback sockets and
// real physics (RobotAgent threads, HostController, lockstep World), touching no other file.
// Also: which family each built-in allocator gets, and the registry's refusals.
// Ports 39000-39019, addresses 127.0.90.x.
#include "agents/strategy_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <typeinfo>
#include <vector>

#include "agents/robot_agent.h"
#include "agents_loopback_support.h"
#include "net/address.h"

namespace garcia::agents {
namespace {

using testing::LoopbackTeam;
using testing::TeamSpec;

constexpr const char* kClaims = "test-claims-in-turn";

// Robots claim targets one at a time, the highest address first. A claim travels as
// Q|ip|BID|k|target|cost to every robot of the decision (k: the claimant's turn); the robot
// whose turn it is claims its cheapest target not yet claimed once it holds every earlier
// claim, so every robot ends with the same assignment. A claim that does not come within
// answer_timeout_s ends the round "failed".
class ClaimsInTurnStrategy final : public DecisionStrategy {
 public:
  void round_began(RobotContext& r) override {
    (void)r;
    claims_.clear();
    turns_.clear();
  }
  void decide(RobotContext& r, SimNanos now) override {
    (void)canonical_matrix(r, now);  // rows ascending, own row from the PREFs
    Round& round = r.round();
    turns_.assign(round.rows.rbegin(), round.rows.rend());  // highest address first
    r.set_phase(AgentPhase::kRounds);
    round.phase_started = now;
    advance(r, now);
  }
  bool on_message(RobotContext& r, const net::Message& m, SimNanos now) override {
    (void)r, (void)now;
    const auto* bid = std::get_if<net::QueryBid>(&m.body);
    if (bid == nullptr) return false;
    claims_[m.sender] = bid->target;
    return true;
  }
  void advance(RobotContext& r, SimNanos now) override {
    Round& round = r.round();
    const std::string& self = r.config().address;
    std::vector<bool> taken(round.targets.size(), false);
    for (std::size_t k = 0; k < turns_.size(); ++k) {
      const std::string& who = turns_[k];
      if (who == self && !claims_.count(self)) claim(r, static_cast<int>(k), taken);
      const auto it = claims_.find(who);
      if (it == claims_.end()) {  // an earlier claim is not in yet
        if (now >= round.phase_started + from_seconds(r.config().answer_timeout_s)) {
          r.end_round("failed", "no claim from " + who, now);
        }
        return;
      }
      if (it->second >= 0 && it->second < static_cast<int>(taken.size())) {
        taken[static_cast<std::size_t>(it->second)] = true;
      }
    }
    round.rec.assignment.clear();
    for (const std::string& a : round.rows) round.rec.assignment.push_back(claims_.at(a));
    round.rec.own_target = claims_.at(self);
    round.rec.rounds = static_cast<int>(turns_.size());
    round.rec.decided_s = to_seconds(now);
    round.stamp_decided();
    if (round.rec.own_target < 0) {
      r.end_round("no-target", "every target was claimed before its turn", now);
    } else {
      r.drive_to(round.rec.own_target, now);
    }
  }

 private:
  void claim(RobotContext& r, int turn, const std::vector<bool>& taken) {
    Round& round = r.round();
    int best = -1;
    for (std::size_t j = 0; j < taken.size(); ++j) {
      if (!taken[j] && (best < 0 || round.own_row[j] < round.own_row[static_cast<size_t>(best)])) {
        best = static_cast<int>(j);
      }
    }
    claims_[r.config().address] = best;
    const double cost = best < 0 ? 0.0 : round.own_row[static_cast<size_t>(best)];
    for (const std::string& a : round.rows) {
      if (a != r.config().address) r.send(a, net::QueryBid{turn, best, cost});
    }
    ++round.rec.messages;
  }

  std::map<std::string, int> claims_;  // address -> claimed target (-1: none left)
  std::vector<std::string> turns_;     // the decision's robots, the highest address first
};

void register_claims_once() {
  static const bool done = [] {
    StrategyEntry e;
    e.name = kClaims;
    e.description = "robots claim their cheapest free target in turn, highest address first";
    e.algorithm = true;
    e.make = [](const AgentConfig&, const alloc::AllocatorRegistry&) {
      return std::make_unique<ClaimsInTurnStrategy>();
    };
    StrategyRegistry::global().add(std::move(e));
    return true;
  }();
  (void)done;
}

// The rule above, recomputed from a recorded matrix (rows ascending by address).
std::vector<int> claims_of(const std::vector<std::vector<double>>& costs) {
  std::vector<int> out(costs.size(), -1);
  std::vector<bool> taken(costs.empty() ? 0 : costs[0].size(), false);
  for (std::size_t i = costs.size(); i-- > 0;) {
    for (std::size_t j = 0; j < taken.size(); ++j) {
      if (!taken[j] && (out[i] < 0 || costs[i][j] < costs[i][static_cast<size_t>(out[i])])) {
        out[i] = static_cast<int>(j);
      }
    }
    if (out[i] >= 0) taken[static_cast<size_t>(out[i])] = true;
  }
  return out;
}

TEST(StrategyRegistry, ATestOnlyStrategyDecidesAndDrivesATeamOverRealSockets) {
  register_claims_once();
  TeamSpec s;
  s.block = 90;
  s.udp_port = 39000;
  s.tcp_port = 39001;
  s.starts = {{9, 0}, {9, 3}, {9, 6}};
  s.targets = {{4, 1}, {4, 4}, {4, 7}, {1, 7}};
  s.agent.allocator = kClaims;
  s.agent.beacon_min_s = 0.5;
  s.agent.beacon_max_s = 1.5;
  s.agent.answer_timeout_s = 10;
  LoopbackTeam team(s);
  ASSERT_TRUE(team.run_round(120)) << "the round did not finish";
  const AgentResult r0 = team.agents()[0]->result();
  ASSERT_EQ(r0.decisions.size(), 1u);
  const DecisionRecord& d0 = r0.decisions[0];
  const std::vector<int> expected = claims_of(d0.costs);
  // The highest address (robot 2) claimed first: the rule is not an allocator of the registry.
  EXPECT_EQ(expected, (std::vector<int>{0, 1, 2}));
  for (int i = 0; i < 3; ++i) {
    const AgentResult r = team.agents()[static_cast<std::size_t>(i)]->result();
    ASSERT_EQ(r.decisions.size(), 1u) << "robot " << i;
    const DecisionRecord& d = r.decisions[0];
    EXPECT_EQ(d.allocator, kClaims);
    EXPECT_FALSE(d.distributed);
    EXPECT_EQ(d.rounds, 3) << "robot " << i;
    EXPECT_EQ(d.messages, 1) << "robot " << i << " sent its one claim";
    EXPECT_EQ(d.assignment, expected) << "robot " << i << " holds another assignment";
    EXPECT_EQ(d.outcome, "arrived") << "robot " << i << ": " << d.detail;
    // On its claimed target, as the physics has it (ground truth within the cell).
    const net::Cell want = s.targets[static_cast<std::size_t>(expected[static_cast<size_t>(i)])];
    const Pose2 p = team.world().true_pose(i);
    const maps::GridSpec& g = team.world().grid();
    EXPECT_EQ(g.cell_of(p.x, p.y), want) << "robot " << i << " at " << p.x << ", " << p.y;
    EXPECT_LT(std::hypot(p.x - g.cell_center_x(want.col), p.y - g.cell_center_y(want.row)), 0.1)
        << "robot " << i;
  }
}

TEST(StrategyRegistry, EachBuiltInAllocatorGetsItsFamily) {
  alloc::AllocatorRegistry allocators;
  auto family = [&](const std::string& allocator, MissionPolicy mission) {
    AgentConfig c;
    c.allocator = allocator;
    c.mission = mission;
    const std::unique_ptr<DecisionStrategy> s = StrategyRegistry::global().make(c, allocators);
    return std::string(typeid(*s).name());
  };
  const std::string centralized = family("hungarian", MissionPolicy::kSingle);
  const std::string routes = family("hungarian", MissionPolicy::kRoutes);
  const std::string rounds = family("auction", MissionPolicy::kSingle);
  const std::string thesis = family("coupled-selection-thesis", MissionPolicy::kSingle);
  EXPECT_NE(centralized, routes);
  EXPECT_NE(centralized, rounds);
  EXPECT_NE(rounds, thesis);
  EXPECT_EQ(family("column-decided", MissionPolicy::kSingle), centralized);
  EXPECT_EQ(family("ssi-auction", MissionPolicy::kAutonomous), routes);
  EXPECT_EQ(family("auction", MissionPolicy::kRoutes), rounds);  // distributed first
}

TEST(StrategyRegistry, RefusesUnknownNamesAndTakenOnes) {
  register_claims_once();
  alloc::AllocatorRegistry allocators;
  AgentConfig c;
  c.allocator = "no-such-allocator";
  try {
    (void)StrategyRegistry::global().make(c, allocators);
    FAIL() << "an unknown allocator was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no-such-allocator"), std::string::npos) << what;
    EXPECT_NE(what.find("hungarian"), std::string::npos) << what;
    EXPECT_NE(what.find(kClaims), std::string::npos) << "algorithms are listed too: " << what;
  }
  StrategyEntry again;
  again.name = kClaims;
  again.algorithm = true;
  again.make = [](const AgentConfig&, const alloc::AllocatorRegistry&) {
    return std::make_unique<ClaimsInTurnStrategy>();
  };
  EXPECT_THROW(StrategyRegistry::global().add(again), std::invalid_argument);
  StrategyEntry family_without_rule;
  family_without_rule.name = "test-family";
  family_without_rule.make = again.make;
  EXPECT_THROW(StrategyRegistry::global().add(family_without_rule), std::invalid_argument);
  const auto names = StrategyRegistry::global().algorithm_names();
  EXPECT_NE(std::find(names.begin(), names.end(), kClaims), names.end());
}

}  // namespace
}  // namespace garcia::agents
