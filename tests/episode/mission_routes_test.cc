// Route allocators driving missions end to end (src/agents/agent_routes.cc, episode_rig.cc,
// mission_result.cc): real MuJoCo physics, agent threads, the built-in host and loopback
// sockets in lockstep. Ports 22500-22549, distinct per TEST.
#include <gtest/gtest.h>

#include <algorithm>

#include "episode/episode.h"
#include "episode/mission_json.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class MissionRoutesTest : public testing::NoMujocoWarnings {};

Scenario shipped(const std::string& name, int udp, const std::string& dir) {
  Scenario s = load_scenario_file((testing::source_dir() / "scenarios" / name).string());
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  s.outputs.image = false;
  return s;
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
    const EpisodeRun run = run_episode(s);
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

}  // namespace
}  // namespace garcia::episode
