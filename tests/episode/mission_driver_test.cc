// Missions end to end (src/episode/mission_driver.*, episode_rig.cc, episode_collect.cc): real
// MuJoCo physics, agent threads, the built-in host and loopback sockets in lockstep. Ports
// 22400-22499, distinct per TEST.
#include <gtest/gtest.h>

#include <set>

#include "episode/episode.h"
#include "episode/mission_json.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "mission_checks.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class MissionEpisodeTest : public testing::NoMujocoWarnings {};

Scenario shipped(const std::string& name, int udp, const std::string& dir) {
  return testing::shipped_scenario(name, udp, dir);
}

TEST_F(MissionEpisodeTest, OneShotRunHasOneRoundMission) {
  TempDir tmp("mission-one-shot");
  const Scenario s = shipped("thesis-figure-24.json", 22400, tmp.str());
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_EQ(r.mission.rounds, 1);
  EXPECT_EQ(r.mission.interruptions, 0);
  int served = 0;
  for (const MissionTargetOut& t : r.mission.targets) served += t.served_s ? 1 : 0;
  EXPECT_EQ(served, 3);  // 3 robots, 4 targets: one is never assigned
  for (const RobotOut& ro : r.robots) {
    ASSERT_TRUE(ro.target.has_value());
    const MissionTargetOut& t = r.mission.targets[static_cast<std::size_t>(*ro.target)];
    EXPECT_EQ(t.served_by, std::optional<int>(ro.index));
    ASSERT_TRUE(ro.arrival_s.has_value());
    EXPECT_DOUBLE_EQ(*t.served_s, *ro.arrival_s);  // service_s 0: served on arrival
    EXPECT_EQ(r.mission.robots[static_cast<std::size_t>(ro.index)].tasks,
              std::vector<int>{*ro.target});
    EXPECT_DOUBLE_EQ(r.mission.robots[static_cast<std::size_t>(ro.index)].wasted_m, 0);
  }
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

TEST_F(MissionEpisodeTest, TwelveTasksOnIdleServeEveryTargetOnceWithEachAllocator) {
  int port = 22410;
  for (const char* allocator : {"hungarian", "column-decided-corrected", "auction"}) {
    SCOPED_TRACE(allocator);
    TempDir tmp(std::string("mission-12-") + allocator);
    Scenario s = shipped("mission-12-tasks.json", port, tmp.str());
    port += 2;
    s.allocator.name = allocator;
    const EpisodeRun run = run_episode(s, testing::test_options());
    const EpisodeResult& r = run.result;
    ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
    testing::expect_all_served_once(r);
    // 3 robots, 12 targets: at least four rounds; targets appearing at 120 s are served after.
    EXPECT_GE(r.mission.rounds, 4);
    EXPECT_GE(*r.mission.makespan_s, 120.0);
    EXPECT_EQ(r.watchdog_fires, 0u);
    EXPECT_GE(r.messages.by_type.at("CONTROL.BEGIN"), static_cast<std::uint64_t>(r.mission.rounds));
    write_episode_outputs(run);
    EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  }
}

TEST_F(MissionEpisodeTest, MissionRunIsBitIdenticalOnRepeat) {
  TempDir a("mission-repeat-a"), b("mission-repeat-b");
  testing::expect_same_on_repeat(shipped("mission-12-tasks.json", 22430, a.str()), b.str());
}

TEST_F(MissionEpisodeTest, CancelledTargetIsNotServedAndTheMissionCompletes) {
  TempDir tmp("mission-cancel");
  Scenario s = shipped("mission-12-tasks.json", 22440, tmp.str());
  EventSpec cancel;
  cancel.at_s = 10;
  cancel.kind = EventKind::kCancel;
  cancel.target = 11;  // appears at 120 s: cancelled before anyone knew of it
  s.events.push_back(cancel);
  const EpisodeResult r = run_episode(s, testing::test_options()).result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_FALSE(r.mission.targets[11].served_s.has_value());
  EXPECT_FALSE(r.mission.targets[11].first_assigned_s.has_value());
  for (std::size_t j = 0; j < 11; ++j) EXPECT_TRUE(r.mission.targets[j].served_s) << j;
}

TEST_F(MissionEpisodeTest, TimeLimitNamesTheOpenTargets) {
  TempDir tmp("mission-limit");
  Scenario s = shipped("mission-12-tasks.json", 22450, tmp.str());
  s.time_limit_s = 60;  // targets appear until 120 s
  const EpisodeResult r = run_episode(s, testing::test_options()).result;
  EXPECT_EQ(r.outcome, Outcome::kTimeLimit);
  EXPECT_NE(r.reason.find("open targets"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("11 (5, 7)"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.mission.targets[11].served_s.has_value());
}

TEST_F(MissionEpisodeTest, AFailedRobotsTargetIsServedByAnother) {
  TempDir tmp("mission-failure");
  const Scenario s = shipped("robot-failure.json", 22460, tmp.str());
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  // Robot 1 was sent to a target, failed on its way at 6 s and never served it.
  const MissionRobotOut& failed = r.mission.robots[1];
  EXPECT_EQ(failed.failed_s, std::optional<double>(6.0));
  ASSERT_EQ(failed.tasks.size(), 1u);
  const int lost = failed.tasks[0];
  const MissionTargetOut& t = r.mission.targets[static_cast<std::size_t>(lost)];
  ASSERT_TRUE(t.served_by.has_value());
  EXPECT_NE(*t.served_by, 1);
  EXPECT_EQ(t.reassigned, 1);
  EXPECT_GT(*t.served_s, 6.0);
  EXPECT_GT(failed.wasted_m, 0.1);  // it drove toward the target it never served
  EXPECT_LT(failed.idle_s, 6.0);    // the time it was switched off is not idle time
  testing::expect_all_served_once(r);
  EXPECT_GE(r.mission.rounds, 2);
  // The failed robot stopped where it was: it never reached a target cell.
  EXPECT_FALSE(r.robots[1].reached.value_or(false));
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

}  // namespace
}  // namespace garcia::episode
