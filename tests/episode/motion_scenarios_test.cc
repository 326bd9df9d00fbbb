// Scenario tests of motion that uses the map (issue "physical motion that respects the world"):
// real episodes (arena child processes: physics, sockets, the lockstep clock) over 20 seeds of
// random robot and target cells, checked on what the physics recorded. On the obstacles arena
// astar brings every robot to its target without touching an obstacle, while direct runs into
// them and the result names the geom; prioritized completes every seed there; on the thesis map
// prioritized moves 8 robots to 8 targets with no robot-robot contact. Ports 22700-22899.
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
const std::set<std::string> kObstacles = {"wall_north", "wall_south", "wall_east",  "wall_west",
                                          "box_a",      "box_b",      "inner_wall", "pillar_a",
                                          "pillar_b",   "ball"};

// 20 seeds of `robots` robots and as many targets on `arena` with `planner`, 2 at a time.
std::vector<SweepRow> run_seeds(const TempDir& tmp, const std::string& arena,
                                const std::string& planner, int robots, int base_port) {
  // The base of scenarios/motion-planners.json, so these are that sweep's episodes (the same
  // random cells) and the README's figures are what this test keeps.
  json base = json::parse(
      testing::read_file((testing::source_dir() / "scenarios/thesis-figure-24.json").string()));
  base["outputs"]["image"] = false;
  base["outputs"]["messages"] = false;
  const json spec = {{"base", base},
                     {"allocators", {"hungarian"}},
                     {"planners", {planner}},
                     {"arenas", {arena}},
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

// Every robot reaches and none touches an obstacle. astar plans one robot at a time; a robot
// whose target is another's only way through (seed 11: the passage between the inner wall and
// box_b) waits on a cell off their paths until they have passed (plan/parking.h).
// prioritized, which plans the team and delays an arrival until the target can stay occupied,
// needs no such rule.
void expect_obstacle_free(const std::vector<SweepRow>& rows, int robots, int min_completed) {
  int completed = 0;
  for (const SweepRow& r : rows) {
    SCOPED_TRACE(r.episode.id);
    ASSERT_TRUE(r.result.is_object()) << r.reason;
    const std::string outcome = r.result["outcome"];
    if (outcome == "completed") {
      ++completed;
      EXPECT_EQ(r.result["reached"]["robots"], robots);
    } else {
      EXPECT_EQ(outcome, "not_reached");
      EXPECT_NE(r.result.value("reason", "").find("gave up after"), std::string::npos)
          << r.result.value("reason", "");
    }
    for (const json& c : r.result["collisions"]) {
      const std::string a = c["a"], b = c["b"];
      EXPECT_FALSE(kObstacles.count(a) || kObstacles.count(b))
          << "robot-obstacle contact " << a << " / " << b << " at " << c["time_s"];
    }
  }
  EXPECT_GE(completed, min_completed);
}

TEST(MotionScenarios, AstarReachesItsTargetsOnTheObstaclesArenaWithoutTouchingAnObstacle) {
  TempDir tmp("motion-astar");
  expect_obstacle_free(run_seeds(tmp, "obstacles", "astar", 4, 22700), 4, 20);
}

TEST(MotionScenarios, PrioritizedCompletesEverySeedOnTheObstaclesArena) {
  TempDir tmp("motion-prioritized-obstacles");
  expect_obstacle_free(run_seeds(tmp, "obstacles", "prioritized", 4, 22820), 4, 20);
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
    if (outcome == "not_reached" && named) ++blocked_by_obstacle;
    // Every not_reached names its cause: an obstacle geom or the robot it ran into.
    if (outcome == "not_reached") {
      EXPECT_TRUE(named || reason.find("blocked by r") != std::string::npos ||
                  reason.find("contact with r") != std::string::npos)
          << reason;
    }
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
