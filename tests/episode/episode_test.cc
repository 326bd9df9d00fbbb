// Tests of src/episode/episode.*: whole episodes with real MuJoCo physics, agent threads, the
// host and loopback sockets. Ports 22000-22099, distinct per TEST.
#include "episode/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/overrides.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class EpisodeTest : public testing::NoMujocoWarnings {};

Scenario on_ports(Scenario s, int udp, const std::string& dir) {
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  return s;
}

TEST_F(EpisodeTest, DefaultEpisodeEndToEnd) {
  TempDir tmp("default");
  const Scenario s = on_ports(default_scenario(), 22000, tmp.str());
  const EpisodeRun run = run_episode(s, testing::test_options());
  write_episode_outputs(run);
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.agreement);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.reason, "");
  ASSERT_EQ(r.robots.size(), 3u);
  int assigned = 0;
  for (const RobotOut& ro : r.robots) {
    ASSERT_TRUE(ro.target.has_value())
        << "robot " << ro.index << " has no target (3 robots, 4 targets)";
    ++assigned;
    ASSERT_TRUE(ro.distance_to_target_m.has_value());
    EXPECT_LT(*ro.distance_to_target_m, 0.05) << "robot " << ro.index << " ended off its target";
    EXPECT_TRUE(ro.arrival_s.has_value());
    EXPECT_EQ(ro.reached, std::optional<bool>(true));
    EXPECT_EQ(ro.stopped_by, std::optional<std::string>("NORMAL"));
    EXPECT_EQ(ro.stops, 0);
    EXPECT_EQ(ro.replans, 0);
    // The paths do not cross: no two robots come within a cell of each other.
    ASSERT_TRUE(ro.min_robot_distance_m.has_value());
    EXPECT_GT(*ro.min_robot_distance_m, 0.5) << "robot " << ro.index;
    EXPECT_GT(ro.path_length_m, 0.4);
    ASSERT_FALSE(ro.behaviours.empty());
    for (const BehaviourOut& b : ro.behaviours) EXPECT_EQ(b.status, "NORMAL");
  }
  EXPECT_EQ(assigned, 3);
  EXPECT_TRUE(r.decided);
  EXPECT_EQ(r.reached, 3);
  EXPECT_EQ(r.with_target, 3);
  EXPECT_NE(one_line_summary(r).find("completed: 3 robots, 4 targets, reached 3 of 3, agreement "
                                     "yes, valid yes"),
            std::string::npos)
      << one_line_summary(r);
  EXPECT_EQ(r.decision.iterations, 8);  // Figure 24: eight iterations
  // "auto" on the thesis map (no blocked cell) is the thesis's planner; costs stay euclidean.
  EXPECT_EQ(r.scenario.planner, "thesis-grid");
  EXPECT_EQ(r.scenario.allocator.costs, "euclidean");
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_TRUE(r.falls.empty());
  EXPECT_EQ(r.watchdog_fires, 0u);
  EXPECT_GT(r.messages.total, 0u);
  EXPECT_GT(r.messages.by_type.at("Q.PREF"), 0u);
  EXPECT_EQ(r.messages.by_type.at("CONTROL.BEGIN"), 1u);
  EXPECT_EQ(r.messages.dropped, 0u);
  EXPECT_GE(r.cost.gap_m, -1e-9);
  EXPECT_NEAR(r.cost.gap_m, r.cost.chosen_m - r.cost.optimal_m, 1e-9);
  // The files.
  for (const char* f : {"result.json", "trajectories.csv", "messages.jsonl", "paths.png"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.file(f))) << f;
  }
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  const auto samples = read_trajectories_csv(tmp.file("trajectories.csv"));
  EXPECT_GT(samples.size(), 3u * 100);
  const auto len = path_lengths(samples, 3);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(len[static_cast<std::size_t>(i)],
                r.robots[static_cast<std::size_t>(i)].path_length_m, 0.1);
}

// Two robots facing away from their nearest targets (see tests/episode/assignment_cost_test.cc):
// on straight-line costs each takes its nearest, on path costs (turns included) they swap, and
// result.json's cost is taken on the costs the robots used.
TEST(ShortReason, KeepsAShortReasonAndCutsALongOneAtAClause) {
  EXPECT_EQ(short_reason("robot 1 (127.0.0.11): never decided"),
            "robot 1 (127.0.0.11): never decided");
  std::string reason;
  for (int i = 0; i < 100; ++i) {
    reason += (i ? "; " : "") + ("robot " + std::to_string(i) + " is 1.20 m short of its target");
  }
  const std::string s = short_reason(reason, 200);
  EXPECT_LT(s.size(), 300u) << s;
  EXPECT_EQ(s.rfind("robot 0 is 1.20 m short of its target; robot 1 ", 0), 0u) << s;
  EXPECT_NE(s.find("; ... and 95 more (the full reason is in result.json)"), std::string::npos) << s;
  EXPECT_EQ(s.find("robot 5 "), std::string::npos) << s;  // cut at a clause, not inside one
  const std::string one(500, 'x');  // one clause longer than the limit
  EXPECT_EQ(short_reason(one, 100), std::string(100, 'x') + "... (the full reason is in result.json)");
}

TEST_F(EpisodeTest, PathCostsChangeTheAssignment) {
  Scenario s;
  s.robots = {{{2, 0}, "S"}, {{2, 3}, "N"}};
  s.targets = {{0, 1}, {5, 1}};
  s.allocator.name = "hungarian";
  s.planner = "direct";
  s.time_limit_s = 120;
  s.outputs.image = false;
  for (const std::string costs : {"euclidean", "path"}) {
    TempDir tmp("costs-" + costs);
    s.allocator.costs = costs;
    const EpisodeResult r =
        run_episode(on_ports(s, costs == "path" ? 22096 : 22094, tmp.str()), testing::test_options()).result;
    ASSERT_EQ(r.outcome, Outcome::kCompleted) << costs << ": " << r.reason;
    const std::vector<std::optional<int>> want = costs == "path"
                                                     ? std::vector<std::optional<int>>{1, 0}
                                                     : std::vector<std::optional<int>>{0, 1};
    EXPECT_EQ(r.assignment, want) << costs;
    EXPECT_NEAR(r.cost.chosen_m, costs == "path" ? 3.094 : 2.921, 1e-3) << costs;
    EXPECT_NEAR(r.cost.gap_m, 0.0, 1e-9) << costs;
    EXPECT_EQ(r.scenario.allocator.costs, costs);
    EXPECT_EQ(r.scenario.planner, "direct");
  }
}

TEST_F(EpisodeTest, LockstepIsDeterministic) {
  TempDir a("det-a"), b("det-b");
  Scenario s = default_scenario();
  s.outputs.image = false;
  s.seed = 7;
  const EpisodeRun ra = run_episode(on_ports(s, 22010, a.str()), testing::test_options());
  const EpisodeRun rb = run_episode(on_ports(s, 22010, b.str()), testing::test_options());
  write_episode_outputs(ra);
  write_episode_outputs(rb);
  nlohmann::json ja = without_run_dependent(to_json(ra.result));
  nlohmann::json jb = without_run_dependent(to_json(rb.result));
  EXPECT_EQ(ja.dump(1), jb.dump(1));
  EXPECT_EQ(testing::read_file(a.file("trajectories.csv")),
            testing::read_file(b.file("trajectories.csv")));
  EXPECT_EQ(ra.result.outcome, Outcome::kCompleted);
}

TEST_F(EpisodeTest, RealtimeClockIsPaced) {
  TempDir tmp("realtime");
  Scenario s = on_ports(default_scenario(), 22030, tmp.str());
  s.clock.mode = ClockMode::kRealtime;
  s.clock.rtf = 40;
  s.outputs.image = false;
  const EpisodeRun run = run_episode(s, testing::test_options());
  EXPECT_EQ(run.result.outcome, Outcome::kCompleted) << run.result.reason;
  EXPECT_TRUE(run.result.valid);
  // Paced at 40x: the wall time is at least sim/40 (minus scheduling slack), never far faster.
  EXPECT_GT(run.result.wall_time_s, run.result.sim_time_s / 40 * 0.9);
  EXPECT_LT(run.result.rtf, 44);
}

TEST_F(EpisodeTest, MoreRobotsThanTargetsShowsTheListingFlaw) {
  TempDir tmp("flaw");
  Scenario s =
      on_ports(load_scenario_file(
                   (testing::source_dir() / "scenarios/more-robots-than-targets.json").string()),
               22020, tmp.str());
  s.outputs.image = false;
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  // Two robots on one target cannot both stand on it: the episode did not complete (it said
  // `completed` before robots had to reach their targets, which was not true).
  EXPECT_EQ(r.outcome, Outcome::kNotReached) << r.reason;
  EXPECT_EQ(exit_code(r.outcome), 7);
  EXPECT_EQ(r.with_target, 4);
  EXPECT_LT(r.reached, 4);
  EXPECT_NE(r.reason.find("not reached"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.agreement);  // every robot ran the same faulty listing on the same matrix
  EXPECT_FALSE(r.valid);     // ... and it gave two robots one target
  ASSERT_EQ(r.robots.size(), 4u);
  ASSERT_TRUE(r.robots[1].target && r.robots[3].target);
  EXPECT_EQ(*r.robots[1].target, *r.robots[3].target);
  EXPECT_NE(r.reason.find("held by robots 1 and 3"), std::string::npos) << r.reason;
  // The physical run records what happened: they meet at the target.
  bool met = false;
  for (const CollisionOut& c : r.collisions) met = met || (c.a == "r1" && c.b == "r3");
  EXPECT_TRUE(met) << "no r1-r3 collision recorded";
  ASSERT_TRUE(r.robots[1].reached && r.robots[3].reached);
  EXPECT_FALSE(*r.robots[1].reached && *r.robots[3].reached) << "both on one cell centre";
  EXPECT_TRUE(r.robots[1].min_robot_distance_m && *r.robots[1].min_robot_distance_m < 0.3);
  // The corrected allocator on the same scenario is valid and drives nobody into anybody.
  TempDir tmp2("flaw-fixed");
  Scenario fixed = on_ports(s, 22022, tmp2.str());
  fixed.allocator.name = "column-decided-corrected";
  const EpisodeRun run2 = run_episode(fixed, testing::test_options());
  EXPECT_TRUE(run2.result.valid);
  EXPECT_EQ(run2.result.outcome, Outcome::kCompleted) << run2.result.reason;
}

TEST_F(EpisodeTest, TimeLimitIsReported) {
  TempDir tmp("limit");
  Scenario s = on_ports(default_scenario(), 22040, tmp.str());
  s.time_limit_s = 3;  // the far robot needs ~20 s
  s.outputs.image = false;
  const EpisodeRun run = run_episode(s, testing::test_options());
  EXPECT_EQ(run.result.outcome, Outcome::kTimeLimit);
  EXPECT_EQ(exit_code(run.result.outcome), 3);
  EXPECT_NE(run.result.reason.find("time limit"), std::string::npos);
  EXPECT_NEAR(run.result.sim_time_s, 3.0, 0.05);
}

// 10 robots, 45 targets on open-40x40: every PREF (45 pairs, about 540 bytes) is over the
// 512-byte buffer and travels as PREFC parts. With and without loss (10% of every message and
// part), the team decides with validity and agreement and every robot takes a target.
TEST_F(EpisodeTest, ATeamWhosePrefsDoNotFitDecidesOnTheOpenArena) {
  for (const double loss : {0.0, 0.1}) {
    SCOPED_TRACE("loss " + std::to_string(loss));
    TempDir tmp("chunked");
    ScenarioOverrides o;
    o.arena = "open-40x40";
    o.robots = 10;
    o.targets = 45;
    Scenario s = apply_overrides(default_scenario(), o, builtin_catalog(GARCIA_MODELS_DIR));
    s.network.loss = loss;
    s.outputs.image = false;
    s.outputs.trajectories = false;
    const EpisodeResult r = run_episode(on_ports(s, loss > 0 ? 22092 : 22090, tmp.str()), testing::test_options()).result;
    EXPECT_TRUE(r.agreement) << r.reason;
    EXPECT_TRUE(r.valid) << r.reason;
    ASSERT_EQ(r.robots.size(), 10u);
    for (const RobotOut& ro : r.robots) {
      EXPECT_TRUE(ro.target.has_value()) << "robot " << ro.index << " decided no target";
    }
    EXPECT_GT(r.messages.by_type.at("Q.PREFC"), 0u);
    EXPECT_EQ(r.messages.by_type.count("Q.PREF"), 0u) << "a 45-pair PREF does not fit";
    EXPECT_EQ(r.messages.rejected, 0u);
    if (loss > 0) {
      EXPECT_GT(r.messages.dropped, 0u);
    }
  }
}

TEST_F(EpisodeTest, InvalidScenarioThrowsNamingTheField) {
  Scenario s = default_scenario();
  s.targets[2] = {12, 3};
  try {
    run_episode(s, testing::test_options());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("targets[2].row"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace garcia::episode
