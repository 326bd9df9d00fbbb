// Whole episodes whose physics is cut into tiles (scenario physics.tiles, physics/tile_set.h):
// the protocol, the decision and the verdict are those of the one-model run, and robots
// driving to targets across tile borders reach them. Ports 27500-27509.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/overrides.h"
#include "episode/result_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class EpisodeTilesTest : public testing::NoMujocoWarnings {};

// 16 robots and 16 targets at random free cells of the 8 x 8 m open field, hungarian, the
// prioritized planner (robots do not touch: the runs compare motion, not contacts).
Scenario sixteen(const std::string& tiles, int threads, int udp, const std::string& dir) {
  ScenarioOverrides o;
  o.arena = "open-16x16";
  o.robots = 16;
  o.targets = 16;
  o.allocator = "hungarian";
  o.planner = "prioritized";
  o.tiles = tiles;
  o.physics_threads = threads;
  Scenario s = apply_overrides(default_scenario(), o, builtin_catalog(GARCIA_MODELS_DIR));
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  s.outputs.image = false;
  return s;
}

TEST_F(EpisodeTilesTest, ATiledTeamDecidesAsOneModelDoesAndReachesItsTargetsAcrossBorders) {
  TempDir a("tiles-one"), b("tiles-four");
  const EpisodeResult one = run_episode(sixteen("1", 1, 27500, a.str()), testing::test_options()).result;
  const EpisodeResult four = run_episode(sixteen("2x2", 2, 27502, b.str()), testing::test_options()).result;
  ASSERT_EQ(one.outcome, Outcome::kCompleted) << one.reason;
  EXPECT_EQ(four.outcome, Outcome::kCompleted) << four.reason;
  EXPECT_EQ(four.assignment, one.assignment) << "the decision does not see the physics' tiles";
  EXPECT_EQ(four.reached, 16);
  EXPECT_EQ(four.physics.tiles, 4);
  EXPECT_GT(four.physics.handovers, 0u) << "some robots drove into another tile";
  EXPECT_EQ(one.physics.tiles, 1);
  const nlohmann::json j = to_json(four);
  EXPECT_EQ(j["physics"]["tiles"], 4);
  EXPECT_EQ(j["scenario"]["physics"]["tiles"], "2x2");
  EXPECT_FALSE(to_json(one).contains("physics")) << "a one-model result is unchanged";
  ASSERT_EQ(four.robots.size(), one.robots.size());
  for (std::size_t i = 0; i < four.robots.size(); ++i) {
    ASSERT_TRUE(four.robots[i].distance_to_target_m.has_value());
    EXPECT_LT(*four.robots[i].distance_to_target_m, 0.05) << "robot " << i;
    // The same motion as in one model (measured: within 6 um after 32 s).
    EXPECT_NEAR(four.robots[i].final_pose.x, one.robots[i].final_pose.x, 0.001) << "robot " << i;
    EXPECT_NEAR(four.robots[i].final_pose.y, one.robots[i].final_pose.y, 0.001) << "robot " << i;
  }
  EXPECT_DOUBLE_EQ(four.sim_time_s, one.sim_time_s);
  EXPECT_TRUE(four.collisions.empty());
}

TEST_F(EpisodeTilesTest, TheSameTiledScenarioGivesTheSameResultWhateverTheThreads) {
  TempDir a("tiles-t1"), b("tiles-t2");
  const EpisodeResult r1 = run_episode(sixteen("2x2", 1, 27504, a.str()), testing::test_options()).result;
  const EpisodeResult r2 = run_episode(sixteen("2x2", 2, 27506, b.str()), testing::test_options()).result;
  ASSERT_EQ(r1.robots.size(), r2.robots.size());
  for (std::size_t i = 0; i < r1.robots.size(); ++i) {
    EXPECT_EQ(r1.robots[i].final_pose.x, r2.robots[i].final_pose.x) << "robot " << i;
    EXPECT_EQ(r1.robots[i].final_pose.y, r2.robots[i].final_pose.y) << "robot " << i;
  }
  EXPECT_EQ(r1.physics.handovers, r2.physics.handovers);
  EXPECT_DOUBLE_EQ(r1.sim_time_s, r2.sim_time_s);
}

TEST_F(EpisodeTilesTest, ABadTileSettingIsRefusedNamingTheFieldAndWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"2by2", "physics.tiles: tiles '2by2' is not COLSxROWS (e.g. 4x4), 1 (one model) or auto"},
      {"100x100", "physics.tiles: tiles must be 1 to 64 per side (got 100 x 100)"}};
  for (const auto& [tiles, message] : cases) {
    Scenario s = default_scenario();
    s.physics.tiles = tiles;
    try {
      run_episode(s, testing::test_options());
      ADD_FAILURE() << tiles << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace garcia::episode
