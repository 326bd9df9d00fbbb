// The decision round as a pure state machine: several AgentCores wired through an in-memory
// bus that passes every message through the real codec (format, then parse), with IdealBody
// bodies. No sockets, no physics.
#include "agents/agent_core.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>

#include "alloc/cost_matrix.h"
#include "agents/pref_costs.h"
#include "core/rng.h"
#include "ideal_body.h"
#include "in_memory_team.h"
#include "net/codec.h"

namespace garcia::agents {
namespace {

using testing::IdealBody;

using testing::kHost;
using testing::kTick;
using testing::Team;

std::string addr(int i) {
  return "127.0.0." + std::to_string(10 + i);
}

void expect_agreement(Team& t, int robots, int targets) {
  const DecisionRecord& first = t.cores[0]->result().decisions.at(0);
  ASSERT_EQ(static_cast<int>(first.robots.size()), robots);
  EXPECT_TRUE(alloc::is_valid(first.assignment, robots, targets))
      << alloc::validity_problem(first.assignment, robots, targets);
  std::set<int> taken;
  for (auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.at(0);
    EXPECT_EQ(d.robots, first.robots);
    EXPECT_EQ(d.costs, first.costs) << "every robot decides on the same wire values";
    EXPECT_EQ(d.assignment, first.assignment);
    EXPECT_EQ(d.own_target, d.assignment.at(static_cast<size_t>(d.self_row)));
    if (d.own_target >= 0) {
      EXPECT_EQ(d.outcome, "arrived");
      EXPECT_EQ(c->own_location()->cell, d.targets.at(static_cast<size_t>(d.own_target)));
      EXPECT_TRUE(taken.insert(d.own_target).second);
    } else {
      EXPECT_EQ(d.outcome, "no-target");
    }
  }
}

TEST(AgentCore, BeaconsAtSeededIntervalsAndCarriesLocOnceKnown) {
  Team t;
  AgentConfig cfg;
  cfg.beacon_min_s = 2;
  cfg.beacon_max_s = 3;
  t.add(addr(0), cfg);
  t.add(addr(1));
  t.run(10);
  std::vector<SimNanos> times;
  int with_loc = 0;
  for (const auto& m : t.host_seen) {
    if (m.sender == addr(0) && std::holds_alternative<net::Beacon>(m.body)) {
      with_loc += std::get<net::Beacon>(m.body).loc.has_value();
    }
  }
  EXPECT_EQ(with_loc, 0);
  EXPECT_GE(t.cores[0]->result().beacons_sent, 4u);  // t=0 plus one every 2..3 s
  EXPECT_LE(t.cores[0]->result().beacons_sent, 6u);
  // Both learned of each other from the beacons.
  EXPECT_EQ(t.cores[0]->known_robots(), std::vector<std::string>{addr(1)});
  EXPECT_EQ(t.cores[1]->known_robots(), std::vector<std::string>{addr(0)});
  t.control(addr(0), net::ControlMap{10, 8});
  t.control(addr(0), net::ControlLoc{{4, 3}, net::Dir::kE});
  t.host_seen.clear();
  t.run(4);
  bool saw = false;
  for (const auto& m : t.host_seen) {
    if (m.sender != addr(0)) continue;
    auto& b = std::get<net::Beacon>(m.body);
    ASSERT_TRUE(b.loc.has_value());
    EXPECT_EQ(b.loc->cell, (net::Cell{4, 3}));
    EXPECT_EQ(b.loc->dir, net::Dir::kE);
    saw = true;
  }
  EXPECT_TRUE(saw);
  // The host's LOC placed the body at the cell centre, facing East.
  EXPECT_EQ(t.bodies[0]->placed(), 1);
  EXPECT_NEAR(t.bodies[0]->pose().x, 3.5 * 0.5, 1e-12);
  EXPECT_NEAR(t.bodies[0]->pose().y, -4.5 * 0.5, 1e-12);
  EXPECT_NEAR(t.bodies[0]->pose().yaw, 0, 1e-12);
}

TEST(AgentCore, SameSeedSameBeaconTimes) {
  auto beacon_times = [](std::uint64_t seed) {
    Team t;
    t.seed = seed;
    t.add(addr(0));
    std::vector<SimNanos> out;
    for (int i = 0; i < 1000; ++i) {
      t.tick();
      if (!t.host_seen.empty()) out.push_back(t.now);
      t.host_seen.clear();
    }
    return out;
  };
  EXPECT_EQ(beacon_times(1), beacon_times(1));
  EXPECT_NE(beacon_times(1), beacon_times(2));
}

TEST(AgentCore, AnswersWhereAndWhatOnlyWhenItHasAnAnswer) {
  Team t;
  AgentCore& a = t.add(addr(0));
  a.on_message(net::Message{addr(5), net::QueryWhere{}}, net::Transport::kTcp, 0);
  a.on_message(net::Message{addr(5), net::QueryWhat{}}, net::Transport::kTcp, 0);
  auto out = a.take_outbox();
  EXPECT_EQ(out.size(), 1u);  // only the start-up beacon: no LOC, no PREF yet
  a.on_message(net::Message{kHost, net::ControlLoc{{2, 2}, net::Dir::kN}}, net::Transport::kTcp, 0);
  a.on_message(net::Message{addr(5), net::QueryWhere{}}, net::Transport::kTcp, 0);
  out = a.take_outbox();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].via, net::Transport::kTcp);
  EXPECT_EQ(out[0].to, addr(5));
  EXPECT_EQ(out[0].message.body, (net::Body{net::QueryLoc{{2, 2}, net::Dir::kN}}));
  EXPECT_EQ(a.known_robots(), std::vector<std::string>{addr(5)});  // learned from the query
}

TEST(AgentCore, ThreeRobotsFourTargetsAgreeAndArrive) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "column-decided-corrected";
  for (int i = 0; i < 3; ++i) t.add(addr(i), cfg);
  t.run(3);  // hear each other's beacons
  t.setup({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}, {1, 7}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  t.run(120, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  expect_agreement(t, 3, 4);
  for (auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions[0];
    EXPECT_TRUE(d.excluded.empty());
    EXPECT_EQ(d.robots[static_cast<size_t>(d.self_row)], c->config().address);
    EXPECT_GE(d.decided_s, d.prefs_sent_s);
    EXPECT_GE(d.motion_end_s, d.decided_s);
    EXPECT_FALSE(d.behaviours.empty());
    for (const auto& b : d.behaviours) EXPECT_EQ(b.status, BehaviorStatus::kNormal);
    // The thesis-grid planner leaves it facing North.
    EXPECT_EQ(c->own_location()->dir, net::Dir::kN);
  }
}

TEST(AgentCore, APoweredOffRobotGoesSilentLeavesTheTeamAndRejoins) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.expected_robots = 3;
  cfg.drop_silent_s = 5;
  cfg.repeat_begin_window_s = 0;
  for (int i = 0; i < 3; ++i) t.add(addr(i), cfg);
  t.run(3);
  t.setup({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  t.run(10, [&] { return t.cores[2]->phase() == AgentPhase::kMoving; });
  ASSERT_EQ(t.cores[2]->phase(), AgentPhase::kMoving);
  t.cores[2]->power_off(t.now);
  EXPECT_FALSE(t.cores[2]->powered());
  EXPECT_TRUE(t.bodies[2]->idle());  // the body stops
  const Pose2 stopped = t.bodies[2]->pose();
  ASSERT_EQ(t.cores[2]->result().decisions.size(), 1u);
  EXPECT_EQ(t.cores[2]->result().decisions[0].outcome, "failed");
  EXPECT_LT(t.cores[2]->result().decisions[0].motion_end_s, 0);
  const std::uint64_t handled = t.cores[2]->result().messages_handled;
  t.host_seen.clear();
  t.run(120, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  // A second round: robots 0 and 1 leave robot 2 out once it has been silent for 5 s.
  t.control_all(net::ControlTar{{{2, 5}, {5, 2}}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  auto two_done = [&] {
    for (int i = 0; i < 2; ++i) {
      const AgentCore& c = *t.cores[static_cast<size_t>(i)];
      if (c.result().decisions.size() < 2 || c.phase() != AgentPhase::kIdle) return false;
    }
    return true;
  };
  t.run(60, two_done);
  ASSERT_TRUE(two_done());
  for (int i = 0; i < 2; ++i) {
    const DecisionRecord& d = t.cores[static_cast<size_t>(i)]->result().decisions.at(1);
    ASSERT_EQ(d.excluded.size(), 1u);
    EXPECT_EQ(d.excluded[0].address, addr(2));
    EXPECT_EQ(d.excluded[0].reason, "silent");
    EXPECT_EQ(d.robots.size(), 2u);
    EXPECT_EQ(d.expected_missing, 0);  // a silent robot was heard of: no waiting for it
  }
  for (const auto& m : t.host_seen) EXPECT_NE(m.sender, addr(2)) << "a switched-off robot sent";
  EXPECT_EQ(t.cores[2]->result().messages_handled, handled);
  EXPECT_EQ(t.cores[2]->result().decisions.size(), 1u);  // it ignored the BEGIN
  EXPECT_EQ(t.bodies[2]->pose().x, stopped.x);
  EXPECT_EQ(t.bodies[2]->pose().y, stopped.y);
  // Back on: it beacons at once with the cell its odometry gives.
  t.host_seen.clear();
  t.cores[2]->power_on(t.now);
  ASSERT_FALSE(t.cores[2]->take_outbox().empty());
  const Pose2 o = t.bodies[2]->pose();
  const Cell c = t.cores[2]->config().grid.cell_of(o.x, o.y);
  ASSERT_TRUE(t.cores[2]->own_location().has_value());
  EXPECT_EQ(t.cores[2]->own_location()->cell, c);
}

TEST(AgentCore, ARobotThatLostBeginIsPulledInByAPeersWhat) {
  for (const char* allocator : {"column-decided-corrected", "auction"}) {
    Team t;
    AgentConfig cfg;
    cfg.allocator = allocator;
    cfg.expected_robots = 3;
    for (int i = 0; i < 3; ++i) t.add(addr(i), cfg);
    t.run(3);
    t.setup({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
    t.run(0.1);
    // BEGIN reaches robots 0 and 1 only: robot 2's copy was lost.
    t.control(addr(0), net::ControlBegin{}, net::Transport::kUdp);
    t.control(addr(1), net::ControlBegin{}, net::Transport::kUdp);
    t.run(120, [&] { return t.all_done(); });
    ASSERT_TRUE(t.all_done()) << allocator;
    expect_agreement(t, 3, 3);
    EXPECT_FALSE(t.cores[0]->result().decisions[0].pulled_in);
    EXPECT_FALSE(t.cores[1]->result().decisions[0].pulled_in);
    const DecisionRecord& late = t.cores[2]->result().decisions[0];
    EXPECT_TRUE(late.pulled_in) << allocator;
    EXPECT_TRUE(late.excluded.empty());
  }
}

TEST(AgentCore, CopiesOfTheSetupAndBeginChangeNothing) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  for (int i = 0; i < 2; ++i) t.add(addr(i), cfg);
  t.run(3);
  t.setup({{9, 0}, {9, 7}}, {{2, 1}, {3, 6}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  // While they move, the host repeats everything (as it does under loss).
  t.run(5, [&] { return t.cores[0]->phase() == AgentPhase::kMoving; });
  ASSERT_EQ(t.cores[0]->phase(), AgentPhase::kMoving);
  t.setup({{9, 0}, {9, 7}}, {{2, 1}, {3, 6}});
  t.control_all(net::ControlBegin{});
  t.run(120, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  // Repeated again after they arrived: still one decision, and nobody was put back on its
  // start cell by the copy of its LOC.
  t.setup({{9, 0}, {9, 7}}, {{2, 1}, {3, 6}});
  t.control_all(net::ControlBegin{});
  t.run(2);
  expect_agreement(t, 2, 2);
  for (size_t i = 0; i < t.cores.size(); ++i) {
    EXPECT_EQ(t.cores[i]->result().decisions.size(), 1u) << addr(static_cast<int>(i));
    EXPECT_EQ(t.bodies[i]->placed(), 1) << "only the first LOC placed the body";
    EXPECT_EQ(t.cores[i]->phase(), AgentPhase::kIdle);
  }
  // A BEGIN after the host changed the targets is a new decision, as in the thesis.
  for (auto& c : t.cores) t.control(c->config().address, net::ControlTar{{{5, 1}, {6, 6}}});
  t.control_all(net::ControlBegin{});
  t.run(120, [&] { return t.all_done(2); });
  ASSERT_TRUE(t.all_done(2));
  for (auto& c : t.cores) EXPECT_EQ(c->result().decisions.size(), 2u);
}

TEST(AgentCore, APeerThatFinishedStillAnswersALateWhatWithItsPref) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.expected_robots = 2;
  for (int i = 0; i < 2; ++i) t.add(addr(i), cfg);
  t.run(3);
  t.setup({{9, 0}, {9, 7}}, {{8, 0}, {3, 6}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  // Every PREF and answer robot 0 sends to robot 1 is lost until robot 0 has decided, driven
  // and ended its round (its target is one square away).
  bool done0 = false;
  for (int i = 0; i < 12000 && !t.all_done(); ++i) {
    t.tick();
    done0 = done0 ||
            (!t.cores[0]->result().decisions.empty() && t.cores[0]->phase() == AgentPhase::kIdle);
    if (done0) continue;
    auto& in = t.inbox[addr(1)];
    std::erase_if(in, [&](const auto& e) {
      return e.first.sender == addr(0) && std::holds_alternative<net::QueryPref>(e.first.body);
    });
  }
  ASSERT_TRUE(done0);
  ASSERT_TRUE(t.all_done());
  const DecisionRecord& late = t.cores[1]->result().decisions.at(0);
  EXPECT_TRUE(late.excluded.empty()) << "robot 0 answered after its round: not left out";
  EXPECT_LT(late.decided_s - late.prefs_sent_s, 5.0) << "answered, not waited out (30 s)";
  expect_agreement(t, 2, 2);
}

// The round reads each peer's PREF as a row once per PREF (round_state.h: Peer caches it): a
// PREF that does not fit the targets and is then replaced by one that does must be read anew,
// and the matrix must hold the replacement's values.
TEST(AgentCore, AReplacedPrefIsReadAgainNotFromTheCache) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.expected_robots = 2;
  cfg.tiebreak = false;
  AgentCore& a = t.add(addr(0), cfg);
  // The peer is not simulated: its messages are put into robot 0's inbox by hand.
  auto from_peer = [&](net::Body b, net::Transport via) {
    t.inbox[addr(0)].push_back({net::Message{addr(1), std::move(b)}, via});
  };
  from_peer(net::Beacon{net::ControlLoc{{9, 7}, net::Dir::kN}}, net::Transport::kUdp);
  t.control(addr(0), net::ControlMap{10, 8}, net::Transport::kUdp);
  t.control(addr(0), net::ControlLoc{{9, 0}, net::Dir::kN});
  t.control(addr(0), net::ControlTar{{{8, 0}, {3, 6}}});
  t.tick();
  t.control(addr(0), net::ControlBegin{}, net::Transport::kUdp);
  t.run(0.1, [&] { return a.phase() == AgentPhase::kWaitPrefs; });
  ASSERT_EQ(a.phase(), AgentPhase::kWaitPrefs);
  // Three pairs for two targets: not a row of this round.
  from_peer(net::QueryPref{{{1.0f, "t0", 0}, {2.0f, "t1", 1}, {3.0f, "t2", 2}}},
            net::Transport::kTcp);
  t.tick();
  t.tick();
  EXPECT_EQ(a.phase(), AgentPhase::kWaitPrefs);
  // The same peer's next PREF fits: the round completes, on its values.
  from_peer(net::QueryPref{{{0.5f, "t1", 1}, {7.25f, "t0", 0}}}, net::Transport::kTcp);
  t.run(60, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  const DecisionRecord& d = a.result().decisions.at(0);
  ASSERT_EQ(d.costs.size(), 2u);
  EXPECT_EQ(d.costs[1], (std::vector<double>{7.25, 0.5}));  // the peer's row (127.0.0.11)
  EXPECT_EQ(d.assignment, (alloc::Assignment{0, 1}));
  EXPECT_TRUE(d.excluded.empty());
}

TEST(AgentCore, FiveRobotsThreeTargetsLeaveTwoWithout) {
  for (const char* allocator : {"hungarian", "column-decided-corrected", "auction", "greedy"}) {
    SCOPED_TRACE(allocator);
    Team t;
    AgentConfig cfg;
    cfg.allocator = allocator;
    cfg.expected_robots = 5;
    for (int i = 0; i < 5; ++i) t.add(addr(i), cfg);
    t.setup({{9, 0}, {9, 2}, {9, 4}, {9, 6}, {5, 5}}, {{0, 0}, {0, 4}, {3, 7}});
    t.control_all(net::ControlBegin{});
    t.run(120, [&] { return t.all_done(); });
    ASSERT_TRUE(t.all_done());
    expect_agreement(t, 5, 3);
    if (std::string(allocator) == "auction") {
      EXPECT_TRUE(t.cores[0]->result().decisions[0].distributed);
      EXPECT_GT(t.cores[0]->result().decisions[0].rounds, 0);
    }
  }
}

TEST(AgentCore, CoupledSelectionRunsInXPrefRounds) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "coupled-selection";
  cfg.expected_robots = 3;
  for (int i = 0; i < 3; ++i) t.add(addr(i), cfg);
  t.setup({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
  t.control_all(net::ControlBegin{});
  t.run(300, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  const DecisionRecord& d = t.cores[0]->result().decisions[0];
  EXPECT_TRUE(d.distributed);
  EXPECT_GT(d.rounds, 1);
  EXPECT_GT(d.messages, 0);
  expect_agreement(t, 3, 3);
}

TEST(AgentCore, UdpLossStillCompletesTheRound) {
  Team t;
  t.udp_loss = 0.2;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.expected_robots = 4;
  for (int i = 0; i < 4; ++i) t.add(addr(i), cfg);
  t.setup({{9, 0}, {9, 2}, {9, 4}, {9, 6}}, {{0, 0}, {0, 4}, {3, 7}, {4, 4}});
  for (int i = 0; i < 4; ++i) t.control(addr(i), net::ControlBegin{});  // by TCP
  t.run(120, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  expect_agreement(t, 4, 4);
}

TEST(AgentCore, SilentRobotIsExcludedAfterTheTimeout) {
  Team t;
  t.silent = {"127.0.0.99"};
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.answer_timeout_s = 5;
  for (int i = 0; i < 3; ++i) t.add(addr(i), cfg);
  t.run(2);
  t.setup({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
  t.control_all(net::ControlBegin{});
  t.run(60, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  expect_agreement(t, 3, 3);
  for (auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions[0];
    ASSERT_EQ(d.excluded.size(), 1u);
    EXPECT_EQ(d.excluded[0].address, "127.0.0.99");
    EXPECT_EQ(d.excluded[0].reason, "no PREF answer");
    EXPECT_GE(d.decided_s - d.prefs_sent_s, 5.0 - 1e-9);
  }
}

TEST(AgentCore, StopWhileMovingFlushesAndWaits) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  t.add(addr(0), cfg);
  t.setup({{9, 0}}, {{0, 7}});
  t.control(addr(0), net::ControlBegin{});
  t.run(5, [&] { return t.cores[0]->phase() == AgentPhase::kMoving; });
  ASSERT_EQ(t.cores[0]->phase(), AgentPhase::kMoving);
  t.control(addr(0), net::ControlStop{});
  t.run(1, [&] { return t.cores[0]->phase() == AgentPhase::kIdle; });
  ASSERT_EQ(t.cores[0]->phase(), AgentPhase::kIdle);
  const DecisionRecord& d = t.cores[0]->result().decisions.at(0);
  EXPECT_EQ(d.outcome, "stopped");
  bool aborted = std::any_of(d.behaviours.begin(), d.behaviours.end(), [](const auto& b) {
    return b.status == BehaviorStatus::kAbort || b.status == BehaviorStatus::kWontExecute;
  });
  EXPECT_TRUE(aborted);
  // A second BEGIN starts a new decision from where it stopped.
  t.control(addr(0), net::ControlBegin{});
  t.run(30, [&] { return t.all_done(2); });
  ASSERT_EQ(t.cores[0]->result().decisions.size(), 2u);
  EXPECT_EQ(t.cores[0]->result().decisions[1].outcome, "arrived");
  EXPECT_EQ(t.cores[0]->own_location()->cell, (net::Cell{0, 7}));
}

TEST(AgentCore, QuitEndsTheAgent) {
  Team t;
  t.add(addr(0));
  t.control(addr(0), net::ControlQuit{});
  t.tick();
  EXPECT_TRUE(t.cores[0]->finished());
  EXPECT_TRUE(t.cores[0]->result().quit);
  auto before = t.cores[0]->result().beacons_sent;
  t.run(5);
  EXPECT_EQ(t.cores[0]->result().beacons_sent, before);  // silent once finished
}

TEST(AgentCore, RejectsBadConfiguration) {
  alloc::AllocatorRegistry reg;
  IdealBody body("r0");
  AgentConfig cfg;
  cfg.address = "not-an-ip";
  EXPECT_THROW(AgentCore(cfg, reg, body, Rng(1)), std::invalid_argument);
  cfg.address = addr(0);
  cfg.allocator = "nope";
  EXPECT_THROW(AgentCore(cfg, reg, body, Rng(1)), std::invalid_argument);
  cfg.allocator = "hungarian";
  cfg.planner = "nope";
  EXPECT_THROW(AgentCore(cfg, reg, body, Rng(1)), std::invalid_argument);
  cfg.planner = "direct";
  cfg.beacon_min_s = 5;
  cfg.beacon_max_s = 1;
  EXPECT_THROW(AgentCore(cfg, reg, body, Rng(1)), std::invalid_argument);
}

// allocator.costs "path": each robot's PREF holds its planner's path costs (pivots included)
// from its cell and facing, as the wire carries them; every robot decides on that matrix.
TEST(AgentCore, PathCostsArePlannedPrefValues) {
  Team t;
  AgentConfig cfg;
  cfg.allocator = "hungarian";
  cfg.costs = "path";
  cfg.tiebreak = false;
  for (int i = 0; i < 2; ++i) t.add(addr(i), cfg);
  t.run(3);
  const std::vector<net::Cell> starts = {{9, 0}, {9, 7}}, targets = {{0, 0}, {5, 2}};
  t.setup(starts, targets);
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  t.run(120, [&] { return t.all_done(); });
  ASSERT_TRUE(t.all_done());
  expect_agreement(t, 2, 2);
  const DecisionRecord& d = t.cores[0]->result().decisions.at(0);
  const auto planner = plan::make_planner("thesis-grid");
  for (int i = 0; i < 2; ++i) {
    plan::PlanRequest from;
    from.grid = maps::GridSpec{10, 8, 0.5};
    from.start = starts[static_cast<size_t>(i)];
    from.facing = net::Dir::kN;
    const std::vector<double> want = own_costs("path", *planner, from, targets);
    const auto row = std::find(d.robots.begin(), d.robots.end(), addr(i)) - d.robots.begin();
    for (size_t j = 0; j < targets.size(); ++j) {
      EXPECT_NEAR(d.costs.at(static_cast<size_t>(row)).at(j), want[j], 1e-5) << i << "," << j;
    }
  }
  // (9, 0) -> (0, 0) is 9 cells straight ahead: 4.5 m, no pivot; (9, 7) -> (5, 2) turns.
  const auto r0 = std::find(d.robots.begin(), d.robots.end(), addr(0)) - d.robots.begin();
  EXPECT_NEAR(d.costs.at(static_cast<size_t>(r0)).at(0), 4.5, 1e-6);
}

TEST(AgentCore, UnknownCostsFailTheRoundNotTheAgent) {
  Team t;
  AgentConfig cfg;
  cfg.costs = "manhattan";
  t.add(addr(0), cfg);
  t.run(1);
  t.setup({{9, 0}}, {{0, 0}});
  t.run(0.1);
  t.control_all(net::ControlBegin{});
  // The core throws where the PREF is computed; the participant loop hands that to on_failure.
  AgentCore& core = *t.cores[0];
  bool thrown = false;
  for (int k = 0; k < 1000 && !thrown; ++k) {
    try {
      t.tick();
    } catch (const std::invalid_argument& e) {
      thrown = true;
      core.on_failure(e.what(), t.now);
    }
  }
  ASSERT_TRUE(thrown);
  EXPECT_EQ(core.phase(), AgentPhase::kIdle);
  ASSERT_FALSE(core.result().decisions.empty());
  const DecisionRecord& d = core.result().decisions[0];
  EXPECT_EQ(d.outcome, "failed");
  EXPECT_NE(d.detail.find("unknown costs 'manhattan'"), std::string::npos) << d.detail;
}

}  // namespace
}  // namespace garcia::agents
