// The radio in whole episodes (real sockets, real MuJoCo, lockstep): a 3 m disc on a 10 x 10 m
// arena delivers no message between robots farther apart than 3 m (checked against
// trajectories.csv and messages.jsonl); a wall between two robots blocks their messages with
// walls: true and not without; the shipped radio-split scenario splits the thesis map's team
// so that column-decided's views disagree and two robots take one target, and with fusion
// centres (radio.vfc) the same team agrees.
// Ports 36100-36199, addresses 127.0.36.x - 127.0.42.x.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/radio_spec.h"
#include "episode/trajectory_csv.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

// Robot positions by (robot, sim time in ms), from trajectories.csv.
class Positions {
 public:
  explicit Positions(const std::string& csv) {
    for (const TrajectorySample& t : read_trajectories_csv(csv)) {
      at_[{t.robot, std::llround(t.t * 1000)}] = {t.x, t.y};
    }
  }
  // Robot i at time t (the last sample at or before it).
  std::pair<double, double> of(int robot, double t) const {
    auto it = at_.upper_bound({robot, std::llround(t * 1000)});
    EXPECT_TRUE(it != at_.begin());
    --it;
    EXPECT_EQ(it->first.first, robot);
    return it->second;
  }

 private:
  std::map<std::pair<int, long long>, std::pair<double, double>> at_;
};

std::vector<json> read_jsonl(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

// The scenario's robot index of `address`, or -1 (the host).
int robot_of(const Scenario& s, const std::string& address) {
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (robot_address(s.network, static_cast<int>(i)) == address) return static_cast<int>(i);
  }
  return -1;
}

Scenario radio_scenario(int block, const std::string& dir) {
  Scenario s = default_scenario();
  s.network.udp_port = 36100 + 2 * block;
  s.network.tcp_port = 36101 + 2 * block;
  s.network.robot_base = "127.0." + std::to_string(36 + block) + ".10";
  s.network.host_address = "127.0." + std::to_string(36 + block) + ".2";
  s.outputs.dir = dir;
  s.outputs.image = false;
  s.outputs.sample_period_s = 0.01;  // every tick: the positions the radio judged by
  s.time_limit_s = 150;
  return s;
}

EpisodeResult run_and_write(const Scenario& s) {
  EpisodeOptions o;
  o.watchdog = std::chrono::milliseconds(20000);
  EpisodeRun run = run_episode(s, o);
  write_episode_outputs(run);
  return run.result;
}

// A shipped scenario on ports udp and udp + 1, its endpoints in 127.0.<block>.x, into `dir`.
Scenario shipped_radio(const std::string& name, int udp, int block, const std::string& dir) {
  Scenario s = testing::shipped_scenario(name, udp, dir);
  s.network.robot_base = "127.0." + std::to_string(block) + ".10";
  s.network.host_address = "127.0." + std::to_string(block) + ".2";
  return s;
}

// `s` again over the perfect radio, on ports udp and udp + 1, into `dir`.
EpisodeResult rerun_perfect(Scenario s, int udp, const std::string& dir) {
  s.radio = RadioSpec{};
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  return run_and_write(s);
}

class RadioEpisode : public testing::NoMujocoWarnings {};

TEST_F(RadioEpisode, DiscOfThreeMetresDeliversNothingBeyondThreeMetres) {
  testing::TempDir tmp("radio-disc");
  Scenario s = radio_scenario(0, tmp.str());
  s.arena = "open-20x20";  // 10 x 10 m
  // A chain: r0 - r1 - r2, 2.55 m apart each, r0 and r2 5 m apart; the host in the middle.
  s.robots = {{{10, 5}, "N"}, {{11, 10}, "N"}, {{10, 15}, "N"}};
  s.targets = {{4, 5}, {4, 10}, {4, 15}};
  set_radio_model(&s.radio, "disc", "test");
  s.radio.config.range_m = 3;
  s.radio.host_cell = Cell{10, 10};
  const EpisodeResult r = run_and_write(s);
  EXPECT_NE(r.outcome, Outcome::kFailed) << r.reason;
  const Positions pos(tmp.file("trajectories.csv"));
  constexpr double kTick = 0.02;  // m: what a robot can move between a sample and a send
  int received = 0, lost = 0;
  std::map<std::string, int> seen;  // every record by verdict, for the failure messages
  for (const json& m : read_jsonl(tmp.file("messages.jsonl"))) {
    ++seen[m["verdict"].get<std::string>() + " " + m["at"].get<std::string>() + "<-" +
           m["src"].get<std::string>()];
    const int to = robot_of(s, m["at"]), from = robot_of(s, m["src"]);
    if (to < 0 || from < 0 || to == from) continue;
    const auto [ax, ay] = pos.of(from, m["sim_s"]);
    const auto [bx, by] = pos.of(to, m["sim_s"]);
    const double d = std::hypot(ax - bx, ay - by);
    if (m["verdict"] == "received") {
      ++received;
      EXPECT_LE(d, 3 + kTick) << m.dump();
    } else if (m["verdict"] == "lost") {
      ++lost;
      EXPECT_EQ(m["reason"], "out of range") << m.dump();
      EXPECT_GT(d, 3 - kTick) << m.dump();
    }
  }
  EXPECT_GT(received, 10) << "neighbours in range hear each other";
  EXPECT_GE(lost, 10) << "r0 and r2 never hear each other (5 beacons each)";
  if (lost <= 10) {
    for (const auto& [k, n] : seen) std::printf("%s: %d\n", k.c_str(), n);
  }
  ASSERT_TRUE(r.radio);
  EXPECT_GT(r.radio->lost.at("out_of_range"), 0u);
  EXPECT_EQ(r.radio->lost.at("blocked_by_wall"), 0u);
  // r1 decided with both, r0 and r2 without each other.
  ASSERT_EQ(r.radio->robots.size(), 3u);
  EXPECT_EQ(r.radio->robots[1].team.size(), 3u);
  EXPECT_EQ(r.radio->robots[0].team.size(), 2u);
  EXPECT_EQ(r.radio->robots[2].team.size(), 2u);
  EXPECT_EQ(r.radio->full_views, 1);
  ASSERT_TRUE(r.radio->staleness_max_s);
  EXPECT_GE(*r.radio->staleness_max_s, *r.radio->staleness_mean_s);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

// The obstacles arena's inner wall runs along x = 0.25 from y = 0.5 to 2.0: robots at (1, 3)
// and (1, 5) stand either side of it, and drive North to (0, 3) and (0, 5), still behind it.
Scenario wall_scenario(int block, const std::string& dir, bool walls) {
  Scenario s = radio_scenario(block, dir);
  s.arena = "obstacles";
  s.planner = "astar";
  s.robots = {{{1, 3}, "N"}, {{1, 5}, "N"}};
  s.targets = {{0, 3}, {0, 5}};
  s.radio.config.walls = walls;
  s.radio.host_cell = Cell{4, 4};  // both robots in its sight
  if (!walls) {  // a disc wider than the arena: a radio that is not perfect, nothing lost
    set_radio_model(&s.radio, "disc", "test");
    s.radio.config.range_m = 100;
  }
  return s;
}

// Messages the two robots of `s` received from each other, by verdict.
std::map<std::string, int> between_robots(const Scenario& s, const std::string& jsonl) {
  std::map<std::string, int> out;
  for (const json& m : read_jsonl(jsonl)) {
    const int to = robot_of(s, m["at"]), from = robot_of(s, m["src"]);
    if (to < 0 || from < 0 || to == from) continue;
    if (m["verdict"] == "received" || m["verdict"] == "lost") {
      ++out[m["verdict"].get<std::string>() + (m.contains("reason") ? ":" + m["reason"].get<std::string>() : "")];
    }
  }
  return out;
}

TEST_F(RadioEpisode, AWallBetweenTwoRobotsBlocksTheirMessagesOnlyWithWalls) {
  testing::TempDir with("radio-walls"), without("radio-nowalls");
  const Scenario sw = wall_scenario(1, with.str(), true);
  const EpisodeResult rw = run_and_write(sw);
  const Scenario so = wall_scenario(2, without.str(), false);
  const EpisodeResult ro = run_and_write(so);
  // Behind the wall each decides alone (its view has only itself): no agreement, but valid.
  EXPECT_EQ(rw.outcome, Outcome::kNoAgreement) << rw.reason;
  EXPECT_TRUE(rw.valid);
  EXPECT_EQ(ro.outcome, Outcome::kCompleted) << ro.reason;
  for (const EpisodeResult* r : {&rw, &ro}) {
    EXPECT_EQ(r->reached, 2) << "both heard the host and reached their targets";
  }
  const auto w = between_robots(sw, with.file("messages.jsonl"));
  const auto o = between_robots(so, without.file("messages.jsonl"));
  EXPECT_EQ(w.count("received"), 0u) << "nothing through the wall";
  ASSERT_TRUE(w.count("lost:blocked by wall"));
  EXPECT_GT(w.at("lost:blocked by wall"), 5);
  EXPECT_EQ(w.size(), 1u);
  ASSERT_TRUE(o.count("received"));
  EXPECT_GT(o.at("received"), 5) << "without walls they hear each other";
  EXPECT_EQ(o.count("lost:blocked by wall"), 0u);
  ASSERT_TRUE(rw.radio && ro.radio);
  EXPECT_GT(rw.radio->lost.at("blocked_by_wall"), 0u);
  EXPECT_EQ(ro.radio->lost.at("blocked_by_wall"), 0u);
  EXPECT_EQ(rw.radio->full_views, 0) << "each decided alone";
  EXPECT_EQ(ro.radio->full_views, 2);
}

// scenarios/radio-split.json: the thesis map's team (Figure 24's cells) under a 2 m disc.
// Robot 0 is 1.5 m from robot 1 and 2.5 m from robot 2, which are 1 m apart: a chain, so robot
// 1 hears both and the ends hear only robot 1; the host (the middle of the south edge) reaches
// all three. Each end decides on a matrix without the other end.
TEST_F(RadioEpisode, ShippedRadioSplitDisagreesAndPutsTwoRobotsOnOneTarget) {
  testing::TempDir tmp("radio-split"), whole("radio-split-perfect");
  Scenario s = shipped_radio("radio-split.json", 36110, 39, tmp.str());
  const EpisodeResult r = run_and_write(s);
  EXPECT_EQ(r.outcome, Outcome::kNoAgreement) << r.reason;
  EXPECT_FALSE(r.agreement) << "column-decided's views disagree";
  EXPECT_NE(r.robots[0].view, r.robots[1].view);
  EXPECT_NE(r.robots[1].view, r.robots[2].view);
  EXPECT_FALSE(r.valid) << "two robots on one target";
  ASSERT_TRUE(r.robots[0].target && r.robots[1].target && r.robots[2].target);
  ASSERT_TRUE(r.radio);
  EXPECT_EQ(r.radio->robots[0].team, (std::vector<std::string>{"127.0.39.10", "127.0.39.11"}));
  EXPECT_EQ(r.radio->robots[2].team, (std::vector<std::string>{"127.0.39.11", "127.0.39.12"}));
  EXPECT_EQ(r.radio->full_views, 1) << "only the middle robot hears the whole team";
  EXPECT_GT(r.radio->lost.at("out_of_range"), 0u);
  EXPECT_FALSE(r.radio->vfc);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  // The same instance over the perfect radio agrees on a valid assignment.
  const EpisodeResult p = rerun_perfect(s, 36112, whole.str());
  EXPECT_EQ(p.outcome, Outcome::kCompleted) << p.reason;
  EXPECT_TRUE(p.agreement && p.valid);
  EXPECT_FALSE(p.radio);
}

// The same split team with fusion centres: robot 10 is the VFC of itself and robot 11, robot
// 11 of robot 12; the middle robot's relays carry each end's beacon and PREF to the other end,
// two hops, so every robot decides on the whole matrix and they agree, as over the perfect
// radio, though the ends never hear each other.
TEST_F(RadioEpisode, ShippedRadioSplitAgreesThroughFusionCentres) {
  testing::TempDir tmp("radio-split-vfc"), whole("radio-split-vfc-perfect");
  Scenario s = shipped_radio("radio-split.json", 36114, 40, tmp.str());
  s.radio.vfc = true;
  const EpisodeResult r = run_and_write(s);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.agreement);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.reached, 3);
  ASSERT_TRUE(r.radio);
  EXPECT_TRUE(r.radio->vfc);
  EXPECT_EQ(r.radio->full_views, 3);
  EXPECT_EQ(r.radio->hops_max, 2);
  ASSERT_EQ(r.radio->robots[0].hops.size(), 1u);
  EXPECT_EQ(r.radio->robots[0].hops[0], (std::vector<int>{0, 1, 2})) << "robot 12's PREF relayed";
  EXPECT_EQ(r.radio->robots[2].hops[0], (std::vector<int>{2, 1, 0}));
  // The ends never heard each other: every message between them that arrived was a relay.
  int relayed = 0;
  for (const json& m : read_jsonl(tmp.file("messages.jsonl"))) {
    const bool ends = (m["at"] == "127.0.40.10" && m["src"] == "127.0.40.12") ||
                      (m["at"] == "127.0.40.12" && m["src"] == "127.0.40.10");
    if (ends) {
      EXPECT_NE(m["verdict"], "received") << m.dump();
    }
    if (m["verdict"] == "received" && m["type"] == "Q.RELAY") ++relayed;
  }
  EXPECT_GE(relayed, 4) << "each end's beacon and PREF reached the other end";
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  // The perfect radio's assignment, robot by robot.
  EXPECT_EQ(rerun_perfect(s, 36116, whole.str()).assignment, r.assignment);
}

// CBBA over a 3 m disc on a 10 x 10 m arena: two robots 8.5 m apart, out of each other's
// range, both closest to the middle target; each bids alone, wins it and drives. Once they come
// within 3 m they hear each other's bids; robot 1, nearer, keeps the middle; robot 0 is outbid,
// turns and drives to the north target. The host's mast reaches both (host_range_m).
TEST_F(RadioEpisode, CbbaDrivesADisconnectedTeamAndAgreesOnceInRange) {
  testing::TempDir tmp("radio-cbba");
  Scenario s = radio_scenario(5, tmp.str());  // 127.0.41.x
  s.network.udp_port = 36118;
  s.network.tcp_port = 36119;
  s.arena = "open-20x20";
  s.robots = {{{10, 1}, "E"}, {{10, 18}, "W"}};
  s.targets = {{10, 10}, {1, 10}};
  s.allocator.name = "cbba";
  set_radio_model(&s.radio, "disc", "test");
  s.radio.config.range_m = 3;
  s.radio.config.host_range_m = 20;
  s.outputs.sample_period_s = 0.1;
  const EpisodeResult r = run_and_write(s);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.agreement && r.valid);
  EXPECT_EQ(r.reached, 2);
  ASSERT_TRUE(r.robots[0].target && r.robots[1].target);
  EXPECT_EQ(*r.robots[0].target, 1) << "robot 0 was outbid on the middle";
  EXPECT_EQ(*r.robots[1].target, 0);
  // Robot 0 first drove toward the middle target: it got well past its start.
  const Positions pos(tmp.file("trajectories.csv"));
  double east = 0;
  for (double t = 0; t < r.sim_time_s; t += 0.1) east = std::max(east, pos.of(0, t).first);
  const double start_x = pos.of(0, 0).first;
  EXPECT_GT(east - start_x, 1.0) << "it drove east before it heard robot 1";
  // Their bids were lost out of range first and heard later.
  double first_heard = -1, last_lost = -1;
  for (const json& m : read_jsonl(tmp.file("messages.jsonl"))) {
    if (m["type"] != "Q.CBBA" || m["at"] != "127.0.41.10" || m["src"] != "127.0.41.11") continue;
    if (m["verdict"] == "received" && first_heard < 0) first_heard = m["sim_s"];
    if (m["verdict"] == "lost") last_lost = m["sim_s"];
  }
  EXPECT_GT(last_lost, 0) << "robot 1's bids were out of range at first";
  EXPECT_GT(first_heard, 2.0) << "robot 0 decided before it could hear robot 1";
  ASSERT_TRUE(r.radio);
  EXPECT_EQ(r.radio->robots[0].team.size(), 2u) << "its view has both robots in the end";
}

// scenarios/radio-range-base.json, the radio-range sweep's base: ten robots under a 3 m disc
// fall into three groups (six, three and one robot) that never hear each other. Column-decided
// decides in each group apart: views disagree and targets are taken twice. CBBA's robots
// resolve their conflicts as they drive into range and end agreed, on a valid assignment.
TEST_F(RadioEpisode, ShippedRadioRangeBaseSplitsColumnDecidedButNotCbba) {
  testing::TempDir tmp("radio-range"), cbba("radio-range-cbba");
  Scenario s = shipped_radio("radio-range-base.json", 36120, 42, tmp.str());
  const EpisodeResult r = run_and_write(s);
  EXPECT_EQ(r.outcome, Outcome::kNoAgreement) << r.reason;
  EXPECT_FALSE(r.valid);
  ASSERT_TRUE(r.radio);
  EXPECT_EQ(r.radio->full_views, 0) << "no robot hears the whole team";
  s.allocator.name = "cbba";
  s.network.udp_port = 36122;
  s.network.tcp_port = 36123;
  s.outputs.dir = cbba.str();
  const EpisodeResult c = run_and_write(s);
  EXPECT_EQ(c.outcome, Outcome::kCompleted) << c.reason;
  EXPECT_TRUE(c.agreement && c.valid);
  EXPECT_EQ(c.reached, 10);
}

}  // namespace
}  // namespace garcia::episode
