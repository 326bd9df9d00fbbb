// Tests of src/episode/mission_result.*: the mission section from hand-made decision records,
// tracker states and trajectories; no sockets.
#include "episode/mission_result.h"

#include <gtest/gtest.h>

#include "episode/default_scenario.h"

namespace garcia::episode {
namespace {

agents::DecisionRecord decision(double begin_s, std::vector<Cell> targets, int own,
                                double decided_s, double end_s) {
  agents::DecisionRecord d;
  d.begin_s = begin_s;
  d.targets = std::move(targets);
  d.own_target = own;
  d.decided_s = decided_s;
  d.motion_end_s = end_s;
  return d;
}

// Robot `robot` on a straight line East from x0 at 1 m/s between t0 and t1 (samples each 0.5 s).
void drive(std::vector<TrajectorySample>* out, int robot, double t0, double t1, double x0) {
  for (double t = t0; t <= t1 + 1e-9; t += 0.5) out->push_back({t, robot, x0 + (t - t0), 0, 0});
}

// Every drive's behaviours that ran and ended other than NORMAL, with the drive's target; a
// behaviour that never ran (WONTEXECUTE after the stop) and NORMAL ones are left out.
TEST(MissionResult, StopsListEveryDrivesStoppedBehaviours) {
  Scenario s = default_scenario();
  s.robots.resize(1);
  s.targets = {{1, 2}, {3, 7}};
  MissionInputs in;
  in.scenario = &s;
  in.agents.resize(1);
  agents::DecisionRecord first = decision(0.5, {{1, 2}, {3, 7}}, 1, 1.0, 6.5);
  first.behaviours = {
      {1, BehaviorKind::kPivot, 0.7, BehaviorStatus::kNormal, from_seconds(1), from_seconds(2)},
      {2, BehaviorKind::kMove, 2.0, BehaviorStatus::kStall, from_seconds(2), from_seconds(6.3)},
      {3, BehaviorKind::kPivot, -0.7, BehaviorStatus::kWontExecute, -1, from_seconds(6.3)}};
  agents::DecisionRecord second = decision(10, {{3, 7}}, 0, 11, 20);
  second.behaviours = {
      {4, BehaviorKind::kMove, 2.0, BehaviorStatus::kNormal, from_seconds(11), from_seconds(20)}};
  in.agents[0].decisions = {first, second};
  in.targets.resize(2);
  in.end_s = 30;
  const MissionOut m = mission_out(in);
  ASSERT_EQ(m.robots.size(), 1u);
  EXPECT_EQ(m.robots[0].tasks, (std::vector<int>{1, 1}));
  ASSERT_EQ(m.robots[0].stops.size(), 1u);
  EXPECT_EQ(m.robots[0].stops[0].task, 1);
  EXPECT_EQ(m.robots[0].stops[0].status, "STALL");
  EXPECT_DOUBLE_EQ(m.robots[0].stops[0].ended_s, 6.3);
}

TEST(MissionResult, TimesTasksWasteAndTotals) {
  Scenario s = default_scenario();
  s.robots.resize(2);
  s.targets = {{1, 2}, {3, 7}, {5, 4}};
  s.timing = {{0, 0}, {10, 0}, {0, 0}};
  MissionInputs in;
  in.scenario = &s;
  in.agents.resize(2);
  // Round 1 (t = 0.5): robot 0 takes target 0, robot 1 target 2. The TAR lists targets 0 and 2.
  in.agents[0].decisions.push_back(decision(0.5, {{1, 2}, {5, 4}}, 0, 1.0, 4.0));
  in.agents[1].decisions.push_back(decision(0.5, {{1, 2}, {5, 4}}, 1, 1.0, 5.0));
  // Round 2 (t = 12.0; robot 1 begins 0.1 s late, pulled in): robot 0 takes target 1 (TAR
  // index 0 of {1, 2}: targets 1 and 2 open, robot 1 ended off target 2), robot 1 target 2.
  in.agents[0].decisions.push_back(decision(12.0, {{3, 7}, {5, 4}}, 0, 13.0, 20.0));
  in.agents[1].decisions.push_back(decision(12.1, {{3, 7}, {5, 4}}, 1, 13.0, 15.0));
  in.targets.resize(3);
  in.targets[0].served_s = 4.0;
  in.targets[0].served_by = 0;
  in.targets[1].served_s = 20.0;
  in.targets[1].served_by = 0;
  in.targets[2].served_s = 15.0;
  in.targets[2].served_by = 1;
  std::vector<TrajectorySample> traj;
  drive(&traj, 1, 1.0, 5.0, 0.0);  // 4 m toward target 2 on the drive that ended off it
  in.trajectory = &traj;
  in.path_length_m = {9.0, 6.0};
  in.failed_s = {std::nullopt, 3.0};
  in.failed_for_s = {0, 0};
  in.end_s = 30.0;
  in.messages = 300;
  const MissionOut m = mission_out(in);
  EXPECT_EQ(m.rounds, 2);
  ASSERT_EQ(m.targets.size(), 3u);
  EXPECT_EQ(m.targets[1].appear_s, 10);
  EXPECT_EQ(m.targets[1].first_assigned_s, std::optional<double>(13.0));
  EXPECT_EQ(m.targets[2].first_assigned_s, std::optional<double>(1.0));
  EXPECT_EQ(m.targets[2].reassigned, 1);  // given in round 1 and again in round 2
  EXPECT_EQ(m.targets[0].reassigned, 0);
  EXPECT_EQ(m.targets[2].served_by, std::optional<int>(1));
  ASSERT_EQ(m.robots.size(), 2u);
  EXPECT_EQ(m.robots[0].tasks, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.robots[1].tasks, (std::vector<int>{2, 2}));
  EXPECT_DOUBLE_EQ(m.robots[0].distance_m, 9.0);
  EXPECT_DOUBLE_EQ(m.robots[0].wasted_m, 0.0);
  EXPECT_NEAR(m.robots[1].wasted_m, 4.0, 1e-9);  // the first drive; the second served it
  EXPECT_DOUBLE_EQ(m.robots[0].idle_s, 30.0 - 3.0 - 7.0);
  EXPECT_DOUBLE_EQ(m.robots[1].idle_s, 30.0 - 4.0 - 2.0);
  EXPECT_EQ(m.robots[1].failed_s, std::optional<double>(3.0));
  EXPECT_EQ(m.makespan_s, std::optional<double>(20.0));
  EXPECT_DOUBLE_EQ(*m.latency_mean_s, (4.0 + 10.0 + 15.0) / 3);
  EXPECT_DOUBLE_EQ(*m.latency_max_s, 15.0);
  EXPECT_DOUBLE_EQ(*m.wait_mean_s, (1.0 + 3.0 + 1.0) / 3);
  EXPECT_DOUBLE_EQ(*m.messages_per_served, 100.0);
}

TEST(MissionResult, NothingServedGivesNulls) {
  Scenario s = default_scenario();
  MissionInputs in;
  in.scenario = &s;
  in.agents.resize(s.robots.size());
  in.targets.resize(s.targets.size());
  in.end_s = 5;
  const MissionOut m = mission_out(in);
  EXPECT_EQ(m.rounds, 0);
  EXPECT_FALSE(m.makespan_s.has_value());
  EXPECT_FALSE(m.latency_mean_s.has_value());
  EXPECT_FALSE(m.wait_mean_s.has_value());
  EXPECT_FALSE(m.messages_per_served.has_value());
  for (const MissionRobotOut& r : m.robots) EXPECT_DOUBLE_EQ(r.idle_s, 5);
}

TEST(MissionResult, RoundsGroupBeginsWithinTheGap) {
  std::vector<agents::AgentResult> a(2);
  a[0].decisions.push_back(decision(1.0, {}, -1, 2, -1));
  a[1].decisions.push_back(decision(1.0 + kRoundGapS * 0.9, {}, -1, 2, -1));
  a[0].decisions.push_back(decision(9.0, {}, -1, 10, -1));
  EXPECT_EQ(round_starts(a), (std::vector<double>{1.0, 9.0}));
}

}  // namespace
}  // namespace garcia::episode
