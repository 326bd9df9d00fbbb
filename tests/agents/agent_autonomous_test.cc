// Autonomous missions as a pure state machine (src/agents/agent_autonomous.cc): AgentCores wired
// through an in-memory bus that passes every message through the real codec, in lockstep ticks
// (what is sent in one tick is handled at the next), with IdealBody bodies. The host sends its
// setup and one BEGIN; every later round the team starts itself on DONE and IDLE.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "agents/agent_core.h"
#include "core/rng.h"
#include "ideal_body.h"
#include "in_memory_team.h"
#include "net/codec.h"

namespace garcia::agents {
namespace {

using testing::IdealBody;

constexpr SimNanos kTick = 10'000'000;  // 10 ms
const char* kHost = "127.0.0.2";

std::string addr(int i) {
  return "127.0.0." + std::to_string(10 + i);
}

// A robot's configuration as an autonomous mission's rig sets it (episode_rig.cc).
AgentConfig autonomous_config(const std::string& allocator = "hungarian") {
  AgentConfig cfg;
  cfg.allocator = allocator;
  cfg.expected_robots = 3;
  cfg.answer_timeout_s = 5;
  cfg.drop_silent_s = 5;
  cfg.repeat_begin_window_s = 0;
  cfg.mission = MissionPolicy::kAutonomous;
  cfg.beacon_min_s = 0.5;
  cfg.beacon_max_s = 1.0;
  return cfg;
}

struct Team {
  alloc::AllocatorRegistry registry;
  std::vector<std::unique_ptr<IdealBody>> bodies;
  std::vector<std::unique_ptr<AgentCore>> cores;
  SimNanos now = 0;
  testing::Inbox inbox;
  std::vector<std::pair<std::string, net::Message>> sent;  // (to, message) of every TCP message
  // Drops a TCP message (to, message) when it returns true.
  std::function<bool(const std::string&, const net::Message&)> drop;

  AgentCore& add(AgentConfig cfg) {
    cfg.address = addr(static_cast<int>(cores.size()));
    cfg.name = "r" + std::to_string(cores.size());
    cfg.grid.rows = 10;
    cfg.grid.cols = 8;
    bodies.push_back(std::make_unique<IdealBody>(cfg.name));
    cores.push_back(
        std::make_unique<AgentCore>(cfg, registry, *bodies.back(), Rng(2000 + cores.size())));
    cores.back()->start(now);
    return *cores.back();
  }
  void route(const std::string& from, const Outgoing& o) {
    net::ParseResult r = net::parse_message(net::format_message(o.message));
    ASSERT_TRUE(r.ok()) << r.reason;
    if (o.via == net::Transport::kUdp) {
      for (auto& c : cores) {
        if (c->config().address != from) inbox[c->config().address].push_back({r.message, o.via});
      }
      return;
    }
    sent.push_back({o.to, r.message});
    if (drop && drop(o.to, r.message)) return;
    inbox[o.to].push_back({r.message, o.via});
  }
  void control(const std::string& to, net::Body body) {
    inbox[to].push_back({net::Message{kHost, std::move(body)}, net::Transport::kTcp});
  }
  void control_all(const net::Body& body) {
    for (auto& c : cores) control(c->config().address, body);
  }
  void tick() {
    now += kTick;
    testing::deliver_tick(cores, bodies, inbox, now);
    for (auto& c : cores) {
      for (auto& o : c->take_outbox()) route(c->config().address, o);
    }
  }
  void run(double seconds, const std::function<bool()>& until = nullptr) {
    const SimNanos end = now + from_seconds(seconds);
    while (now < end) {
      tick();
      if (until && until()) return;
    }
  }
  // Every robot (of the first `n`) idle with at least `decisions` ended records.
  bool settled(std::size_t decisions, std::size_t n = 0) const {
    if (n == 0) n = cores.size();
    for (std::size_t i = 0; i < n; ++i) {
      const AgentCore& c = *cores[i];
      if (c.result().decisions.size() < decisions || c.phase() != AgentPhase::kIdle) return false;
    }
    return true;
  }
  // The host's setup (MAP, LOC, TAR) and one BEGIN.
  void setup_and_begin(const std::vector<net::Cell>& starts,
                       const std::vector<net::Cell>& targets) {
    run(2);  // hear each other's beacons
    control_all(net::ControlMap{10, 8});
    for (std::size_t i = 0; i < cores.size(); ++i) {
      control(cores[i]->config().address, net::ControlLoc{starts[i], net::Dir::kN});
      control(cores[i]->config().address, net::ControlTar{targets});
    }
    run(0.1);
    control_all(net::ControlBegin{});
  }
  // TCP messages of one query type sent so far.
  template <class T>
  int count_sent() const {
    return static_cast<int>(std::count_if(sent.begin(), sent.end(), [](const auto& s) {
      return std::holds_alternative<T>(s.second.body);
    }));
  }
};

// The cells the records of decision `index` arrived on (every robot's).
std::set<std::pair<int, int>> arrived_cells(const Team& t, int index) {
  std::set<std::pair<int, int>> out;
  for (const auto& c : t.cores) {
    for (const DecisionRecord& d : c->result().decisions) {
      if (d.index != index || d.outcome != "arrived" || d.own_target < 0) continue;
      const net::Cell cell = d.targets.at(static_cast<std::size_t>(d.own_target));
      out.insert({cell.row, cell.col});
    }
  }
  return out;
}

// One BEGIN, five targets, three robots with one target each per round: the second round is
// started by the team itself, in one tick, on the two targets nobody served, with the same
// rows and targets everywhere; then nothing is open and no third round begins.
TEST(AgentAutonomous, TheTeamStartsTheNextRoundItselfOnTheUnservedTargets) {
  Team t;
  for (int i = 0; i < 3; ++i) t.add(autonomous_config());
  const std::vector<net::Cell> targets = {{0, 0}, {2, 5}, {5, 2}, {1, 7}, {7, 3}};
  t.setup_and_begin({{9, 0}, {9, 4}, {9, 7}}, targets);
  t.run(60, [&] { return t.settled(2); });
  ASSERT_TRUE(t.settled(2));
  const DecisionRecord& first = t.cores[0]->result().decisions.at(0);
  const DecisionRecord& second = t.cores[0]->result().decisions.at(1);
  EXPECT_EQ(first.trigger, "begin");
  EXPECT_EQ(second.trigger, "autonomous");
  const std::set<std::pair<int, int>> served = arrived_cells(t, 0);
  ASSERT_EQ(served.size(), 3u);
  std::vector<net::Cell> open;
  for (const net::Cell& c : targets) {
    if (!served.count({c.row, c.col})) open.push_back(c);
  }
  for (const auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.at(1);
    EXPECT_EQ(d.trigger, "autonomous") << c->config().address;
    EXPECT_DOUBLE_EQ(d.begin_s, second.begin_s) << "the team begins in one tick";
    EXPECT_EQ(d.targets, open) << "TAR minus the cells served (DONE)";
    EXPECT_EQ(d.robots, second.robots);
    EXPECT_EQ(d.costs, second.costs);
    EXPECT_EQ(d.assignment, second.assignment);
    EXPECT_TRUE(d.excluded.empty());
    // It began only after every robot of the first round had ended it.
    for (const auto& other : t.cores) {
      EXPECT_GT(d.begin_s, other->result().decisions.at(0).motion_end_s);
    }
  }
  EXPECT_EQ(arrived_cells(t, 1).size(), 2u);
  t.run(20);
  for (const auto& c : t.cores) EXPECT_EQ(c->result().decisions.size(), 2u) << "nothing open";
  // Five tasks served: five DONEs to each of the two peers.
  EXPECT_EQ(t.count_sent<net::QueryDone>(), 5 * 2);
  EXPECT_GT(t.count_sent<net::QueryIdle>(), 0);
}

// A TAR from the host (a target appeared) is enough: no BEGIN, the idle team begins at once.
TEST(AgentAutonomous, ATarAloneStartsARoundOfTheIdleTeam) {
  Team t;
  for (int i = 0; i < 3; ++i) t.add(autonomous_config("column-decided-corrected"));
  t.setup_and_begin({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
  t.run(60, [&] { return t.settled(1); });
  ASSERT_TRUE(t.settled(1));
  t.run(5);
  for (const auto& c : t.cores) ASSERT_EQ(c->result().decisions.size(), 1u);
  const double tar_at = to_seconds(t.now);
  t.control_all(net::ControlTar{{{4, 4}}});
  t.run(30, [&] { return t.settled(2); });
  ASSERT_TRUE(t.settled(2));
  int sent_there = 0;
  for (const auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.at(1);
    EXPECT_EQ(d.trigger, "autonomous");
    EXPECT_NEAR(d.begin_s, tar_at + 0.01, 1e-9) << "begun in the tick the TAR was handled";
    EXPECT_EQ(d.targets, (std::vector<net::Cell>{{4, 4}}));
    sent_there += d.own_target == 0 ? 1 : 0;
  }
  EXPECT_EQ(sent_there, 1);
}

// A task's service time is held before DONE and IDLE: the next round waits for it.
TEST(AgentAutonomous, AnArrivedTaskIsHeldForItsServiceTimeBeforeTheNextRound) {
  Team t;
  AgentConfig cfg = autonomous_config();
  const net::Cell slow{2, 5};
  cfg.task_service.push_back(TaskService{slow, 3.0});
  for (int i = 0; i < 3; ++i) t.add(cfg);
  t.setup_and_begin({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, slow, {5, 2}, {1, 7}});
  t.run(60, [&] { return t.settled(2); });
  ASSERT_TRUE(t.settled(2));
  double slow_end = -1;
  for (const auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.at(0);
    if (d.own_target >= 0 && d.targets.at(static_cast<std::size_t>(d.own_target)) == slow) {
      slow_end = d.motion_end_s;
    }
  }
  ASSERT_GE(slow_end, 0) << "someone was sent to the slow task";
  for (const auto& c : t.cores) {
    EXPECT_GE(c->result().decisions.at(1).begin_s, slow_end + 3.0);
  }
}

// A robot switched off mid-drive says nothing: the others wait until it is silent, then run a
// round without it on the target it never served.
TEST(AgentAutonomous, ASilentRobotIsLeftOutAndItsTargetIsRedone) {
  Team t;
  for (int i = 0; i < 3; ++i) t.add(autonomous_config());
  t.setup_and_begin({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}});
  t.run(10, [&] { return t.cores[2]->phase() == AgentPhase::kMoving; });
  ASSERT_EQ(t.cores[2]->phase(), AgentPhase::kMoving);
  t.cores[2]->power_off(t.now);
  const DecisionRecord lost = t.cores[2]->result().decisions.at(0);
  const net::Cell lost_cell = lost.targets.at(static_cast<std::size_t>(lost.own_target));
  const double off_at = to_seconds(t.now);
  t.run(60, [&] { return t.settled(2, 2); });
  ASSERT_TRUE(t.settled(2, 2));
  for (int i = 0; i < 2; ++i) {
    const DecisionRecord& d = t.cores[static_cast<std::size_t>(i)]->result().decisions.at(1);
    EXPECT_EQ(d.trigger, "autonomous");
    EXPECT_GE(d.begin_s, off_at + 4.0) << "it waited for the robot to fall silent (5 s)";
    ASSERT_EQ(d.excluded.size(), 1u);
    EXPECT_EQ(d.excluded[0].address, addr(2));
    EXPECT_EQ(d.excluded[0].reason, "silent");
    EXPECT_EQ(d.targets, (std::vector<net::Cell>{lost_cell}));
  }
  EXPECT_EQ(arrived_cells(t, 1), (std::set<std::pair<int, int>>{{lost_cell.row, lost_cell.col}}));
  EXPECT_EQ(t.cores[2]->result().decisions.size(), 1u);
}

// A robot that lost a peer's IDLE stays idle while the others begin; their WHAT (after the IDLE
// it did get from them) pulls it in, and the team still agrees.
TEST(AgentAutonomous, ARobotThatLostAnIdleIsPulledInByItsPeersRound) {
  Team t;
  for (int i = 0; i < 3; ++i) t.add(autonomous_config());
  bool dropped = false;
  t.drop = [&](const std::string& to, const net::Message& m) {
    // Every IDLE robot 1 sends robot 2 after the first round, until one other was dropped.
    if (to != addr(2) || m.sender != addr(1) || !std::holds_alternative<net::QueryIdle>(m.body)) {
      return false;
    }
    dropped = true;
    return true;
  };
  t.setup_and_begin({{9, 0}, {9, 4}, {9, 7}}, {{0, 0}, {2, 5}, {5, 2}, {1, 7}, {7, 3}});
  t.run(60, [&] { return t.settled(2); });
  ASSERT_TRUE(t.settled(2));
  EXPECT_TRUE(dropped);
  const DecisionRecord& late = t.cores[2]->result().decisions.at(1);
  EXPECT_EQ(late.trigger, "pulled-in");
  EXPECT_TRUE(late.pulled_in);
  const DecisionRecord& ref = t.cores[0]->result().decisions.at(1);
  EXPECT_EQ(ref.trigger, "autonomous");
  EXPECT_EQ(t.cores[1]->result().decisions.at(1).trigger, "autonomous");
  EXPECT_GT(late.begin_s, ref.begin_s);
  for (const auto& c : t.cores) {
    const DecisionRecord& d = c->result().decisions.at(1);
    EXPECT_TRUE(d.excluded.empty()) << c->config().address;
    EXPECT_EQ(d.targets, ref.targets);
    EXPECT_EQ(d.assignment, ref.assignment);
  }
}

// One robot and a peer played by the test (from_peer feeds it the peer's messages): the peer
// beacons, falls silent, and the robot's first round runs without it, up to its end.
struct RobotAndSilentPeer {
  Team t;
  AgentCore* c = nullptr;
  const std::string peer = addr(1);
  void from_peer(net::Body body) {
    t.inbox[addr(0)].push_back({net::Message{peer, std::move(body)}, net::Transport::kTcp});
  }
  RobotAndSilentPeer() {
    AgentConfig cfg = autonomous_config();
    cfg.expected_robots = 1;
    c = &t.add(cfg);
    from_peer(net::Beacon{net::ControlLoc{{0, 7}, net::Dir::kN}});
    t.run(6);  // the peer falls silent: the first round runs without it
    t.setup_and_begin({{9, 0}}, {{0, 0}});
    t.run(30, [&] { return t.settled(1); });
  }
};

// After a round, a late WHAT of that round (its sender has not said IDLE since) is answered
// and starts nothing; the same query after the sender's IDLE means it has begun again. One
// robot and a peer played by the test (its beacon, IDLE and WHAT are fed directly).
TEST(AgentAutonomous, OnlyRoundTrafficAfterAPeersIdlePullsAnIdleRobotIn) {
  RobotAndSilentPeer r;
  Team& t = r.t;
  AgentCore& c = *r.c;
  auto from_peer = [&](net::Body body) { r.from_peer(std::move(body)); };
  ASSERT_TRUE(t.settled(1));
  t.run(1);  // its IDLE is out; nothing is open
  from_peer(net::Beacon{net::ControlLoc{{0, 7}, net::Dir::kN}});  // heard again
  t.control(addr(0), net::ControlTar{{{4, 4}}});
  t.run(0.5);
  EXPECT_EQ(c.phase(), AgentPhase::kIdle) << "the peer has not said IDLE: no round";
  from_peer(net::QueryWhat{});
  t.run(0.5);
  EXPECT_EQ(c.phase(), AgentPhase::kIdle) << "a late WHAT of the round just run";
  ASSERT_EQ(c.result().decisions.size(), 1u);
  // IDLE, then WHAT in the same tick: the peer had finished and has begun again.
  from_peer(net::QueryIdle{1});
  from_peer(net::QueryWhat{});
  t.tick();
  EXPECT_NE(c.phase(), AgentPhase::kIdle);
  t.run(30, [&] { return t.settled(2); });
  ASSERT_EQ(c.result().decisions.size(), 2u);
  EXPECT_EQ(c.result().decisions[1].trigger, "pulled-in");
  EXPECT_EQ(c.result().decisions[1].targets, (std::vector<net::Cell>{{4, 4}}));
}

// A PREF may be a late answer to a WHAT of the round just run: after the peer's IDLE it neither
// pulls the robot in nor makes the peer busy again; the team (the peer idle) begins on its own.
TEST(AgentAutonomous, APrefAfterAPeersIdleIsNoSignThatItBeganAgain) {
  RobotAndSilentPeer r;
  Team& t = r.t;
  AgentCore& c = *r.c;
  auto from_peer = [&](net::Body body) { r.from_peer(std::move(body)); };
  ASSERT_TRUE(t.settled(1));
  t.run(1);
  from_peer(net::Beacon{net::ControlLoc{{0, 7}, net::Dir::kN}});
  from_peer(net::QueryIdle{1});
  from_peer(net::QueryPref{{{3.0f, "t0", 0}}});
  t.tick();
  EXPECT_EQ(c.phase(), AgentPhase::kIdle) << "nothing open yet";
  t.control(addr(0), net::ControlTar{{{4, 4}}});
  t.tick();
  EXPECT_NE(c.phase(), AgentPhase::kIdle) << "the peer is still idle: the team begins";
  t.run(30, [&] { return t.settled(2); });
  ASSERT_EQ(c.result().decisions.size(), 2u);
  EXPECT_EQ(c.result().decisions[1].trigger, "autonomous");
}

// DONE drops the cell from the open targets, IDLE of an older round than one already heard is
// dropped, and neither makes a robot of a non-autonomous run do anything.
TEST(AgentAutonomous, DoneAndIdleAreIgnoredOutsideAutonomousMissions) {
  Team t;
  AgentConfig cfg = autonomous_config();
  cfg.mission = MissionPolicy::kRoutes;
  cfg.expected_robots = 1;
  for (int i = 0; i < 2; ++i) t.add(cfg);
  t.run(2);
  AgentCore& c = *t.cores[0];
  t.control(addr(0), net::ControlMap{10, 8});
  t.control(addr(0), net::ControlLoc{{9, 0}, net::Dir::kN});
  t.control(addr(0), net::ControlTar{{{1, 1}}});
  t.run(0.1);
  c.on_message(net::Message{addr(1), net::QueryDone{{1, 1}}}, net::Transport::kTcp, t.now);
  c.on_message(net::Message{addr(1), net::QueryIdle{3}}, net::Transport::kTcp, t.now);
  t.run(3);
  EXPECT_EQ(c.phase(), AgentPhase::kIdle);
  EXPECT_TRUE(c.result().decisions.empty());
  // BEGIN still finds its target: DONE did not remove it.
  t.control(addr(0), net::ControlBegin{});
  t.run(20, [&] { return !c.result().decisions.empty(); });
  ASSERT_EQ(c.result().decisions.size(), 1u);
  EXPECT_EQ(c.result().decisions[0].targets, (std::vector<net::Cell>{{1, 1}}));
  EXPECT_EQ(t.count_sent<net::QueryDone>(), 0);
  EXPECT_EQ(t.count_sent<net::QueryIdle>(), 0);
}

}  // namespace
}  // namespace garcia::agents
