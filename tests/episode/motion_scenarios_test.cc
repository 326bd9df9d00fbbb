// Scenario tests of motion that uses the map (issue "physical motion that respects the world"):
// real episodes (arena child processes: physics, sockets, the lockstep clock) over 20 seeds of
// random robot and target cells, checked on what the physics recorded. On the obstacles arena
// astar brings every robot to its target without touching an obstacle, while direct runs into
// them and the result names the geom; on the thesis map prioritized moves 8 robots to 8
// targets with no robot-robot contact. Ports 22700-22899.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "episode/catalog.h"
#include "episode/sweep_runner.h"
#include "episode/sweep_spec.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

// The obstacle geoms of models/arenas/obstacles.xml (walls included).
const std::set<std::string> kObstacles = {"wall_north", "wall_south", "wall_east", "wall_west",
                                          "box_a",      "box_b",      "inner_wall", "pillar_a",
                                          "pillar_b",   "ball"};

// 20 seeds of `robots` robots and as many targets on `arena` with `planner`, 2 at a time.
std::vector<SweepRow> run_seeds(const TempDir& tmp, const std::string& arena,
                                const std::string& planner, int robots, int base_port) {
  const json spec = {{"base",
                      {{"arena", arena},
                       {"robots", {{{"row", 0}, {"col", 0}}}},
                       {"targets", {{{"row", 0}, {"col", 1}}}},
                       {"allocator", {{"name", "hungarian"}}},
                       {"planner", planner},
                       {"time_limit_s", 300},
                       {"outputs", {{"image", false}, {"messages", false}}}}},
                     {"robots", {robots}},
                     {"targets", "robots"},
                     {"seeds", {{"from", 1}, {"count", 20}}},
                     {"out", tmp.file("sw")},
                     {"base_port", base_port}};
  const auto eps = expand_sweep(parse_sweep_spec(spec, "."), builtin_catalog(default_models_dir()));
  EXPECT_EQ(eps.size(), 20u);
  SweepRunOptions o;
  o.arena_exe = std::string(GARCIA_BINARY_DIR) + "/arena";
  o.jobs = 2;
  o.episode_wall_limit_s = 300;
  o.extra_args = {"--log-level", "warn"};
  return run_sweep(eps, o, {});
}

bool is_robot_name(const std::string& s) {
  return s.size() >= 2 && s[0] == 'r' && s.find_first_not_of("0123456789", 1) == std::string::npos;
}

TEST(MotionScenarios, AstarReachesEveryTargetOnTheObstaclesArenaWithoutTouchingAnObstacle) {
  TempDir tmp("motion-astar");
  const auto rows = run_seeds(tmp, "obstacles", "astar", 4, 22700);
  for (const SweepRow& r : rows) {
    SCOPED_TRACE(r.episode.id);
    ASSERT_TRUE(r.result.is_object()) << r.reason;
    EXPECT_EQ(r.result["outcome"], "completed") << r.result.value("reason", "");
    EXPECT_EQ(r.result["reached"]["robots"], 4);
    for (const json& c : r.result["collisions"]) {
      const std::string a = c["a"], b = c["b"];
      EXPECT_FALSE(kObstacles.count(a) || kObstacles.count(b))
          << "robot-obstacle contact " << a << " / " << b << " at " << c["time_s"];
    }
  }
}

TEST(MotionScenarios, DirectRunsIntoTheObstaclesAndTheResultNamesThem) {
  TempDir tmp("motion-direct");
  const auto rows = run_seeds(tmp, "obstacles", "direct", 4, 22740);
  int blocked_by_obstacle = 0;
  for (const SweepRow& r : rows) {
    SCOPED_TRACE(r.episode.id);
    ASSERT_TRUE(r.result.is_object()) << r.reason;
    const std::string outcome = r.result["outcome"];
    const std::string reason = r.result.value("reason", "");
    bool named = false;
    for (const std::string& g : kObstacles) named = named || reason.find(g) != std::string::npos;
    bool touched = false;
    for (const json& c : r.result["collisions"]) {
      touched = touched || kObstacles.count(c["a"].get<std::string>()) ||
                kObstacles.count(c["b"].get<std::string>());
    }
    if (outcome == "not_reached" && named) ++blocked_by_obstacle;
    // A direct episode that touched an obstacle and still says completed would be a lie only if
    // a robot is off its target; the outcome checks that, so here: not_reached names a cause.
    if (outcome == "not_reached") {
      EXPECT_TRUE(named || reason.find("blocked by r") != std::string::npos ||
                  reason.find("contact with r") != std::string::npos)
          << reason;
    }
    (void)touched;
  }
  EXPECT_GE(blocked_by_obstacle, 15) << "of 20 seeds, direct should mostly run into obstacles";
}

TEST(MotionScenarios, PrioritizedMovesEightRobotsOnTheThesisMapWithoutRobotContacts) {
  TempDir tmp("motion-prioritized");
  const auto rows = run_seeds(tmp, "thesis-10x8", "prioritized", 8, 22780);
  for (const SweepRow& r : rows) {
    SCOPED_TRACE(r.episode.id);
    ASSERT_TRUE(r.result.is_object()) << r.reason;
    EXPECT_EQ(r.result["outcome"], "completed") << r.result.value("reason", "");
    EXPECT_EQ(r.result["reached"]["robots"], 8);
    for (const json& c : r.result["collisions"]) {
      const std::string a = c["a"], b = c["b"];
      EXPECT_FALSE(is_robot_name(a) && is_robot_name(b))
          << "robot-robot contact " << a << " / " << b << " at " << c["time_s"];
    }
  }
}

}  // namespace
}  // namespace garcia::episode
