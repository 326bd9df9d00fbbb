// The on-change replan policy end to end (src/episode/mission_driver.*, HostCore's stop feed):
// real MuJoCo physics, agent threads, the built-in host and loopback sockets in lockstep. A
// change of the mission (a target appears or is cancelled, a robot fails or recovers) makes the
// host STOP every robot and start a new round from where they are. Ports 27400-27499, distinct
// per TEST.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "episode/episode.h"
#include "episode/result_json.h"
#include "mission_checks.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class OnChangeTest : public testing::NoMujocoWarnings {};

Scenario on_change(const std::string& name, int udp, const std::string& dir) {
  return testing::shipped_with(Replan::kOnChange, name, udp, dir);
}

// Behaviours of robot i that a flush cut short while they ran: the Garcia's ABORT status.
int aborted(const EpisodeResult& r, std::size_t i) {
  const auto& b = r.robots[i].behaviours;
  return static_cast<int>(std::count_if(b.begin(), b.end(), [](const BehaviourOut& x) {
    return x.status == "ABORT" && x.started_s >= 0;
  }));
}

// Every allocator the issue names, each on the 12-task mission: every target served exactly
// once (testing::expect_all_served_once), and the mission interrupted at least once (targets
// appear at 20, 45, 70, 95 and 120 s, while robots drive).
TEST_F(OnChangeTest, TwelveTasksServeEveryTargetOnceWithEachAllocator) {
  int port = 27400;
  for (const std::string& allocator : testing::kMissionAllocators) {
    SCOPED_TRACE(allocator);
    TempDir tmp("on-change-12-" + allocator);
    const EpisodeRun run =
        run_episode(testing::twelve_tasks(Replan::kOnChange, allocator, port, tmp.str()), testing::test_options());
    port += 2;
    const EpisodeResult& r = run.result;
    ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
    testing::expect_all_served_once(r);
    EXPECT_EQ(r.watchdog_fires, 0u);
    EXPECT_GE(r.messages.by_type.at("CONTROL.BEGIN"), static_cast<std::uint64_t>(r.mission.rounds));
    // Interruptions are STOPs the host sent while a robot drove; each flushed someone.
    int flushed = 0;
    for (std::size_t i = 0; i < r.robots.size(); ++i) flushed += aborted(r, i);
    EXPECT_LE(r.mission.interruptions, r.mission.rounds);
    EXPECT_GE(r.mission.interruptions, 1);  // targets appear while the team drives
    EXPECT_GE(flushed, 1);
    EXPECT_GE(r.messages.by_type.at("CONTROL.STOP"), 1u);
    write_episode_outputs(run);
    EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  }
}

// Two robots drive to the far corners; a third target appears beside robot 0's start while both
// drive. The host stops both (their move ends ABORT), and the new round sends robot 0 to the new
// target: it turns toward a task other than the one it was driving to.
TEST_F(OnChangeTest, AnAppearingTargetFlushesTheQueueAndTurnsARobotTowardIt) {
  TempDir tmp("on-change-turn");
  Scenario s = on_change("mission-12-tasks.json", 27420, tmp.str());
  s.robots = {{9, 0}, {9, 7}};
  s.targets = {{0, 0}, {0, 7}, {8, 1}};
  s.timing = {{}, {}, {4.0, 0.0}};
  s.allocator.name = "hungarian";
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  testing::expect_all_served_once(r);
  EXPECT_EQ(r.mission.interruptions, 1);
  EXPECT_GE(r.messages.by_type.at("CONTROL.STOP"), 1u);
  // Robot 0's move toward (0, 0) ended ABORT just after the target appeared at 4 s.
  EXPECT_EQ(aborted(r, 0), 1);
  const auto& b0 = r.robots[0].behaviours;
  const auto abort =
      std::find_if(b0.begin(), b0.end(), [](const BehaviourOut& x) { return x.status == "ABORT"; });
  ASSERT_NE(abort, b0.end());
  EXPECT_GE(abort->ended_s, 4.0);
  EXPECT_LT(abort->ended_s, 5.0);
  // It was driving to (0, 0); the round after the STOP sends it to the new target (8, 1).
  const MissionRobotOut& m0 = r.mission.robots[0];
  ASSERT_GE(m0.tasks.size(), 2u);
  EXPECT_EQ(m0.tasks[0], 0);
  EXPECT_EQ(m0.tasks[1], 2);
  EXPECT_EQ(r.mission.targets[2].served_by, std::optional<int>(0));
  // Its drive toward (0, 0) before the STOP served nothing: wasted travel.
  EXPECT_GT(m0.wasted_m, 0.05);
  EXPECT_GE(r.mission.targets[0].reassigned, 1);
}

// robot-failure.json under on-change: the failure interrupts the team at once, and another
// robot serves the failed robot's target.
TEST_F(OnChangeTest, AFailedRobotsTargetIsServedByAnother) {
  TempDir tmp("on-change-failure");
  const Scenario s = on_change("robot-failure.json", 27430, tmp.str());
  const EpisodeResult r = run_episode(s, testing::test_options()).result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  const MissionRobotOut& failed = r.mission.robots[1];
  EXPECT_EQ(failed.failed_s, std::optional<double>(6.0));
  ASSERT_GE(failed.tasks.size(), 1u);
  const MissionTargetOut& t = r.mission.targets[static_cast<std::size_t>(failed.tasks[0])];
  ASSERT_TRUE(t.served_by.has_value());
  EXPECT_NE(*t.served_by, 1);
  EXPECT_GT(*t.served_s, 6.0);
  testing::expect_all_served_once(r);
  EXPECT_GE(r.mission.interruptions, 1);  // the others were driving when robot 1 failed
}

TEST_F(OnChangeTest, RunIsBitIdenticalOnRepeat) {
  TempDir a("on-change-repeat-a"), b("on-change-repeat-b");
  testing::expect_same_on_repeat(on_change("mission-12-tasks.json", 27440, a.str()), b.str());
}

}  // namespace
}  // namespace garcia::episode
