// Tests of src/episode/motion_outcome.*: reached / stopped_by / min_robot_distance_m from a
// hand-made result and trajectory, and the not_reached reason. No physics, no sockets.
#include "episode/motion_outcome.h"

#include <gtest/gtest.h>

#include <cmath>

namespace garcia::episode {
namespace {

BehaviourOut behaviour(const std::string& status, double started, double ended) {
  return {"move", 0.5, status, started, ended};
}

// Robot 0 reached target 0 (0.04 m off); robot 1 stalled 0.94 m short of target 1 after running
// into r0; robot 2 had no target.
EpisodeResult two_robots_and_a_spare() {
  EpisodeResult r;
  r.scenario.reach_radius_m = 0.10;
  for (int i = 0; i < 3; ++i) {
    RobotOut ro;
    ro.index = i;
    ro.address = "127.0.0.1" + std::to_string(i);
    r.robots.push_back(ro);
  }
  r.robots[0].target = 0;
  r.robots[0].target_cell = Cell{1, 2};
  r.robots[0].distance_to_target_m = 0.04;
  r.robots[0].arrival_s = 9.0;
  r.robots[0].behaviours = {behaviour("NORMAL", 1, 4), behaviour("NORMAL", 4, 9)};
  r.robots[1].target = 1;
  r.robots[1].target_cell = Cell{5, 4};
  r.robots[1].distance_to_target_m = 0.94;
  r.robots[1].arrival_s = 7.5;
  r.robots[1].behaviours = {behaviour("NORMAL", 1, 3), behaviour("STALL", 3, 7.5),
                            behaviour("WONTEXECUTE", -1, 7.5)};
  r.collisions = {{2.0, "r1", "wall_north"}, {6.2, "r0", "r1"}, {8.0, "r1", "r2"}};
  return r;
}

// Three robots on a line, sampled twice: 1 m then 0.3 m apart (r0-r1), r2 2 m further.
std::vector<TrajectorySample> line_samples() {
  std::vector<TrajectorySample> t;
  for (const double at : {0.0, 0.05}) {
    const double gap = at == 0.0 ? 1.0 : 0.3;
    t.push_back({at, 0, 0, 0});
    t.push_back({at, 1, gap, 0});
    t.push_back({at, 2, gap + 2, 0});
  }
  return t;
}

TEST(MotionOutcomeTest, ReachedFollowsTheRadiusAndOnlyArrivalsKeepTheirTime) {
  EpisodeResult r = two_robots_and_a_spare();
  fill_motion_outcomes(&r, line_samples());
  EXPECT_EQ(r.robots[0].reached, std::optional<bool>(true));
  EXPECT_EQ(r.robots[1].reached, std::optional<bool>(false));
  EXPECT_FALSE(r.robots[2].reached.has_value());  // no target, nothing to reach
  EXPECT_EQ(r.reached, 1);
  EXPECT_EQ(r.with_target, 2);
  EXPECT_EQ(r.robots[0].arrival_s, std::optional<double>(9.0));
  EXPECT_FALSE(r.robots[1].arrival_s.has_value());  // idle at 7.5 s, but not there

  EpisodeResult wide = two_robots_and_a_spare();
  wide.scenario.reach_radius_m = 1.0;
  fill_motion_outcomes(&wide, line_samples());
  EXPECT_EQ(wide.reached, 2);
  EXPECT_EQ(wide.robots[1].arrival_s, std::optional<double>(7.5));
}

TEST(MotionOutcomeTest, StoppedByIsTheLastBehaviourThatRan) {
  EpisodeResult r = two_robots_and_a_spare();
  fill_motion_outcomes(&r, line_samples());
  EXPECT_EQ(r.robots[0].stopped_by, std::optional<std::string>("NORMAL"));
  EXPECT_EQ(r.robots[1].stopped_by, std::optional<std::string>("STALL"));  // not WONTEXECUTE
  EXPECT_FALSE(r.robots[2].stopped_by.has_value());
}

TEST(MotionOutcomeTest, MinRobotDistanceComesFromSamplesTakenTogether) {
  EpisodeResult r = two_robots_and_a_spare();
  fill_motion_outcomes(&r, line_samples());
  ASSERT_TRUE(r.robots[0].min_robot_distance_m.has_value());
  EXPECT_NEAR(*r.robots[0].min_robot_distance_m, 0.3, 1e-12);
  EXPECT_NEAR(*r.robots[1].min_robot_distance_m, 0.3, 1e-12);
  EXPECT_NEAR(*r.robots[2].min_robot_distance_m, 2.0, 1e-12);

  EpisodeResult alone;
  alone.robots.resize(1);
  fill_motion_outcomes(&alone, {{0.0, 0, 0, 0}, {0.05, 0, 1, 0}});
  EXPECT_FALSE(alone.robots[0].min_robot_distance_m.has_value());
}

TEST(MotionOutcomeTest, TheReasonNamesTheRobotTheStatusAndTheBlocker) {
  EpisodeResult r = two_robots_and_a_spare();
  fill_motion_outcomes(&r, line_samples());
  // The contact with r2 at 8.0 s came after the stall ended: r0 at 6.2 s blocked it.
  EXPECT_EQ(describe_not_reached(r),
            "robot 1 (127.0.0.11): target 1 at (5, 4) not reached, 0.94 m from its centre: "
            "STALL in a move at 7.5 s, blocked by r0");
}

TEST(MotionOutcomeTest, AFallAndADriftAreNamedToo) {
  EpisodeResult r = two_robots_and_a_spare();
  r.falls = {{5.5, "r1"}};
  r.robots[0].distance_to_target_m = 0.15;  // every behaviour NORMAL, yet 0.15 m off
  fill_motion_outcomes(&r, line_samples());
  EXPECT_EQ(r.reached, 0);
  EXPECT_EQ(describe_not_reached(r),
            "robot 0 (127.0.0.10): target 0 at (1, 2) not reached, 0.15 m from its centre: "
            "every behaviour ended NORMAL; last contact with r1 at 6.2 s; robot 1 (127.0.0.11): "
            "target 1 at (5, 4) not reached, 0.94 m from its centre: fell at 5.5 s");
}

TEST(MotionOutcomeTest, AnAttemptTheRobotEndedItselfGivesItsOwnReason) {
  EpisodeResult r = two_robots_and_a_spare();
  r.robots[1].decision_outcome = "gave-up";
  r.robots[1].decision_detail = "gave up after 8 replans: last blocked cell (4, 4) (FRONT_LEFT)";
  r.collisions.clear();
  fill_motion_outcomes(&r, line_samples());
  EXPECT_EQ(describe_not_reached(r),
            "robot 1 (127.0.0.11): target 1 at (5, 4) not reached, 0.94 m from its centre: "
            "gave-up: gave up after 8 replans: last blocked cell (4, 4) (FRONT_LEFT)");
  r.robots[1].decision_outcome = "ledge";
  r.robots[1].decision_detail = "stopped at the table edge in front of cell (5, 4)";
  r.collisions = {{3.0, "r1", "box_a"}};
  EXPECT_EQ(describe_not_reached(r),
            "robot 1 (127.0.0.11): target 1 at (5, 4) not reached, 0.94 m from its centre: "
            "ledge: stopped at the table edge in front of cell (5, 4); last contact with box_a "
            "at 3.0 s");
}

TEST(MotionOutcomeTest, NothingToSayWhenEveryRobotReached) {
  EpisodeResult r = two_robots_and_a_spare();
  r.robots[1].distance_to_target_m = 0.02;
  fill_motion_outcomes(&r, line_samples());
  EXPECT_EQ(describe_not_reached(r), "");
  EXPECT_EQ(r.reached, 2);
}

}  // namespace
}  // namespace garcia::episode
