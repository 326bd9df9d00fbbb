// Route allocators driving missions end to end (src/agents/strategy_routes.cc, episode_rig.cc,
// mission_result.cc): real MuJoCo physics, agent threads, the built-in host and loopback
// sockets in lockstep. Ports 22500-22549, distinct per TEST.
#include <gtest/gtest.h>

#include <algorithm>

#include "episode/episode.h"
#include "episode/mission_json.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class MissionRoutesTest : public testing::NoMujocoWarnings {};

Scenario shipped(const std::string& name, int udp, const std::string& dir) {
  return testing::shipped_scenario(name, udp, dir);
}

// Under a route allocator every target appearing at 0 is on someone's route in the first
// round (4 targets, 3 robots: one robot holds two or more), every target is served exactly
// once, by a robot whose task sequence names it, and a target is on a route again only when a
// later round placed it again (reassigned).
TEST_F(MissionRoutesTest, TwelveTasksOnIdleServeEveryTargetOnceWithRouteAllocators) {
  int port = 22500;
  for (const std::string allocator : {"ssi-auction", "greedy-online"}) {
    SCOPED_TRACE(allocator);
    TempDir tmp("mission-routes-" + allocator);
    Scenario s = shipped("mission-12-tasks.json", port, tmp.str());
    port += 2;
    s.allocator.name = allocator;
    // Map-aware, step by step: a robot parked on a served task is an obstacle a route's later
    // legs must go around (thesis-grid drives open loop into it and ends the round blocked).
    s.planner = "astar";
    const EpisodeRun run = run_episode(s, testing::test_options());
    const EpisodeResult& r = run.result;
    ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
    const MissionOut& m = r.mission;
    ASSERT_EQ(m.targets.size(), 12u);
    std::vector<int> on_routes(12, 0);
    for (const MissionRobotOut& ro : m.robots) {
      for (int t : ro.tasks) ++on_routes.at(static_cast<std::size_t>(t));
    }
    int reassigned = 0;
    for (const MissionTargetOut& t : m.targets) {
      ASSERT_TRUE(t.served_s.has_value()) << "target " << t.index << " never served";
      ASSERT_TRUE(t.served_by.has_value());
      ASSERT_TRUE(t.first_assigned_s.has_value());
      EXPECT_GE(*t.first_assigned_s, t.appear_s);
      const auto& seq = m.robots[static_cast<std::size_t>(*t.served_by)].tasks;
      EXPECT_NE(std::find(seq.begin(), seq.end(), t.index), seq.end())
          << "target " << t.index << " served by robot " << *t.served_by << " not sent there";
      reassigned += t.reassigned;
      EXPECT_EQ(on_routes[static_cast<std::size_t>(t.index)], 1 + t.reassigned) << t.index;
      if (t.appear_s == 0) EXPECT_LT(*t.first_assigned_s, 20.0) << "target " << t.index;
    }
    // A robot that gave up on a task left it open: a later round placed it again (counted).
    int tasks = 0;
    for (int k : on_routes) tasks += k;
    EXPECT_EQ(tasks, 12 + reassigned);
    EXPECT_GE(m.rounds, 2);  // targets appear later: the host ran more rounds
    EXPECT_EQ(r.watchdog_fires, 0u);
    write_episode_outputs(run);
    EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  }
}

// A small static mission (3 robots, the 4 targets known at 0): the first round's routes are
// compared with the exhaustive optimum on the matrices the robots solved; the 12-task mission
// (targets appear later) has no optimum section.
TEST_F(MissionRoutesTest, SmallStaticMissionReportsTheGapToTheExhaustiveOptimum) {
  TempDir tmp("mission-routes-optimum");
  Scenario s = shipped("mission-12-tasks.json", 22510, tmp.str());
  s.targets.resize(4);
  s.timing.resize(std::min<std::size_t>(s.timing.size(), 4));
  s.allocator.name = "ssi-auction";
  s.planner = "astar";
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  ASSERT_TRUE(r.mission.optimum.has_value());
  for (const RouteGapOut* g : {&r.mission.optimum->sum, &r.mission.optimum->makespan}) {
    EXPECT_GT(g->optimum, 0);
    EXPECT_GE(g->cost, g->optimum - 1e-9);
    EXPECT_NEAR(g->gap, g->cost - g->optimum, 1e-9);
    EXPECT_NEAR(g->gap_ratio, g->gap / g->optimum, 1e-9);
  }
  // The longest route is never longer than all routes together.
  EXPECT_LE(r.mission.optimum->makespan.optimum, r.mission.optimum->sum.optimum + 1e-9);
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  const nlohmann::json j = to_json(r);
  ASSERT_TRUE(j["mission"].contains("optimum"));
  EXPECT_DOUBLE_EQ(j["mission"]["optimum"]["sum"]["cost"].get<double>(),
                   r.mission.optimum->sum.cost);

  Scenario later = shipped("mission-12-tasks.json", 22512, tmp.str());
  later.allocator.name = "ssi-auction";
  later.targets.resize(8);  // 8 targets but some appear after 0: not static
  later.timing.resize(std::min<std::size_t>(later.timing.size(), 8));
  later.time_limit_s = 30;  // the first round has decided and driven; the run need not end
  const EpisodeResult r2 = run_episode(later, testing::test_options()).result;
  EXPECT_FALSE(r2.mission.optimum.has_value());
  EXPECT_FALSE(to_json(r2)["mission"].contains("optimum"));
}

}  // namespace
}  // namespace garcia::episode
