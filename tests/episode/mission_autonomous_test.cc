// Autonomous missions end to end (src/agents/agent_autonomous.cc, src/episode/
// mission_autonomous.cc, episode_rig.cc): real MuJoCo physics, agent threads, the built-in host
// and loopback sockets in lockstep. The host sends its setup and one BEGIN, then only TAR when
// targets appear; the robots start every later round themselves on DONE and IDLE. Ports
// 27000-27099, distinct per run.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "episode/episode.h"
#include "episode/mission_driver.h"
#include "episode/mission_json.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "mission_checks.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class MissionAutonomousTest : public testing::NoMujocoWarnings {};

// A shipped scenario with replan autonomous.
Scenario autonomous(const std::string& name, int udp, const std::string& dir) {
  return testing::shipped_with(Replan::kAutonomous, name, udp, dir);
}

std::uint64_t sent(const EpisodeResult& r, const std::string& type) {
  const auto it = r.messages.by_type.find(type);
  return it == r.messages.by_type.end() ? 0 : it->second;
}

// Every target served (ground truth), by a robot that was sent to it; each assignment is a first
// one or a counted re-assignment; the robots announced at most one service per target (one DONE
// to each of the other robots; the last target's DONE, 0.1 s after its service, may come after
// the run has ended). One BEGIN (the setup's): every later round was the team's own.
void expect_served_once_without_begin(const EpisodeResult& r, int peers) {
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  const MissionOut& m = r.mission;
  ASSERT_EQ(m.targets.size(), r.scenario.targets.size());
  int tasks = 0, reassigned = 0;
  for (const MissionRobotOut& ro : m.robots) tasks += static_cast<int>(ro.tasks.size());
  for (const MissionTargetOut& t : m.targets) {
    ASSERT_TRUE(t.served_s.has_value()) << "target " << t.index << " never served";
    ASSERT_TRUE(t.served_by.has_value());
    ASSERT_TRUE(t.first_assigned_s.has_value());
    EXPECT_GE(*t.first_assigned_s, t.appear_s) << "target " << t.index << " assigned early";
    const auto& seq = m.robots[static_cast<std::size_t>(*t.served_by)].tasks;
    EXPECT_NE(std::find(seq.begin(), seq.end(), t.index), seq.end())
        << "target " << t.index << " served by robot " << *t.served_by << " not sent there";
    reassigned += t.reassigned;
  }
  EXPECT_EQ(tasks, static_cast<int>(m.targets.size()) + reassigned);
  const std::size_t per_target = static_cast<std::size_t>(peers);  // each DONE goes to each peer
  EXPECT_LE(sent(r, "Q.DONE"), m.targets.size() * per_target);
  EXPECT_GE(sent(r, "Q.DONE"), (m.targets.size() - 1) * per_target);
  EXPECT_GT(sent(r, "Q.IDLE"), 0u);
  // The setup's BEGIN only: by UDP broadcast, once.
  EXPECT_EQ(sent(r, "CONTROL.BEGIN"), 1u);
  EXPECT_EQ(r.watchdog_fires, 0u);
}

// The host's side, without sockets: a TAR (no round) when targets appear, when one is cancelled
// and when a robot recovers; none while nothing changes; none under on-idle.
TEST(MissionAutonomousDriver, TarIsDueWhenTheKnownTargetsChangeOrARobotRecovers) {
  Scenario s = testing::shipped_scenario("mission-12-tasks.json", 27040, "unused");
  s.mission.replan = Replan::kAutonomous;
  EventSpec cancel;
  cancel.at_s = 30;
  cancel.kind = EventKind::kCancel;
  cancel.target = 5;
  EventSpec fail;
  fail.at_s = 50;
  fail.robot = 2;
  EventSpec recover = fail;
  recover.at_s = 60;
  recover.kind = EventKind::kRecover;
  s.events = {cancel, fail, recover};
  MissionDriver d(s, maps::GridSpec{});
  const std::vector<RobotTick> robots(3);
  const std::vector<agents::AgentPhase> idle(3, agents::AgentPhase::kIdle);
  auto cells = [&](std::vector<int> idx) {
    std::vector<Cell> out;
    for (int j : idx) out.push_back(s.targets[static_cast<std::size_t>(j)]);
    return out;
  };
  d.on_tick(0, robots, idle);
  EXPECT_FALSE(d.take_tar()) << "the setup's TAR carries the targets known at 0";
  d.on_tick(19.99, robots, idle);
  EXPECT_FALSE(d.take_tar());
  EXPECT_FALSE(d.take_round()) << "no BEGIN round under autonomous";
  d.on_tick(20, robots, idle);
  EXPECT_EQ(d.take_tar(), cells({0, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(d.take_tar()) << "taken once";
  d.on_tick(25, robots, idle);
  EXPECT_FALSE(d.take_tar());
  d.on_tick(30, robots, idle);
  EXPECT_EQ(d.take_tar(), cells({0, 1, 2, 3, 4}));
  d.on_tick(45, robots, idle);
  EXPECT_EQ(d.take_tar(), cells({0, 1, 2, 3, 4, 6, 7}));
  EXPECT_EQ(d.on_tick(50, robots, idle).size(), 1u);  // the fail, for the rig to apply
  EXPECT_FALSE(d.take_tar());
  // Nothing appeared, but the robot back on missed what its peers said while it was off.
  EXPECT_EQ(d.on_tick(60, robots, idle).size(), 1u);  // the recover
  EXPECT_EQ(d.take_tar(), cells({0, 1, 2, 3, 4, 6, 7}));
  EXPECT_FALSE(d.take_round());

  s.mission.replan = Replan::kOnIdle;
  MissionDriver on_idle(s, maps::GridSpec{});
  on_idle.on_tick(20, robots, idle);
  EXPECT_FALSE(on_idle.take_tar());
}

// The 12-task mission under autonomous with one-target, distributed and route allocators.
TEST_F(MissionAutonomousTest, TwelveTasksServeEveryTargetOnceWithEachAllocator) {
  int port = 27000;
  for (const std::string& allocator : testing::kMissionAllocators) {
    SCOPED_TRACE(allocator);
    TempDir tmp("mission-auto-" + allocator);
    const EpisodeRun run =
        run_episode(testing::twelve_tasks(Replan::kAutonomous, allocator, port, tmp.str()), testing::test_options());
    port += 2;
    const EpisodeResult& r = run.result;
    expect_served_once_without_begin(r, 2);
    // Targets appear until 120 s: the team ran rounds of its own after the first.
    EXPECT_GE(r.mission.rounds, 3);
    EXPECT_GE(*r.mission.makespan_s, 120.0);
    // Under on-idle these runs end at 128 to 135 s; a round the team did not begin together
    // waits out a 30 s timeout (silence or answer) and ends far later.
    EXPECT_LE(*r.mission.makespan_s, 140.0);
    write_episode_outputs(run);
    EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  }
}

// Robot 1 fails at 6 s on its way: it says nothing more; the others wait until it is silent
// (silence_timeout_s), then serve its target in a round of their own.
TEST_F(MissionAutonomousTest, AFailedRobotsTargetIsServedByAnother) {
  TempDir tmp("mission-auto-failure");
  const Scenario s = autonomous("robot-failure.json", 27020, tmp.str());
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  expect_served_once_without_begin(r, 2);
  const MissionRobotOut& failed = r.mission.robots[1];
  EXPECT_EQ(failed.failed_s, std::optional<double>(6.0));
  ASSERT_EQ(failed.tasks.size(), 1u);
  const MissionTargetOut& t = r.mission.targets[static_cast<std::size_t>(failed.tasks[0])];
  ASSERT_TRUE(t.served_by.has_value());
  EXPECT_NE(*t.served_by, 1);
  EXPECT_EQ(t.reassigned, 1);
  // The others began without it once it had been silent for 30 s.
  EXPECT_GT(*t.served_s, 30.0);
  EXPECT_GE(r.mission.rounds, 2);
  EXPECT_FALSE(r.robots[1].reached.value_or(false));
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

// Robot 1 fails at 6 s and comes back at 12 s: the host sends the open targets again (it missed
// its peers' DONE while off), it says IDLE and the team takes it into its next rounds, where it
// serves a target; a target appearing at 30 s is served too.
Scenario fail_and_recover(int udp, const std::string& dir) {
  Scenario s = autonomous("robot-failure.json", udp, dir);
  EventSpec recover;
  recover.at_s = 12;
  recover.kind = EventKind::kRecover;
  recover.robot = 1;
  s.events.push_back(recover);
  s.targets.push_back(Cell{0, 7});
  TargetTiming later;
  later.appear_s = 30;
  s.timing.resize(s.targets.size());
  s.timing.back() = later;
  return s;
}

TEST_F(MissionAutonomousTest, ARecoveredRobotJoinsTheTeamAgain) {
  TempDir tmp("mission-auto-recover");
  const Scenario s = fail_and_recover(27024, tmp.str());
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  expect_served_once_without_begin(r, 2);
  bool served_after_recovery = false;
  for (const MissionTargetOut& t : r.mission.targets) {
    served_after_recovery = served_after_recovery || (t.served_by == 1 && *t.served_s > 12.0);
  }
  EXPECT_TRUE(served_after_recovery);
  EXPECT_GE(sent(r, "CONTROL.TAR"), 3u * 3u) << "setup, recovery and appearance: TAR to each";
}

// Same scenario and seed, same result (wall-clock fields aside): a mission with a failure, a
// recovery, a target appearing later and three rounds the team began itself.
TEST_F(MissionAutonomousTest, RunIsBitIdenticalOnRepeat) {
  TempDir a("mission-auto-repeat-a"), b("mission-auto-repeat-b");
  const EpisodeRun first =
      testing::expect_same_on_repeat(fail_and_recover(27030, a.str()), b.str());
  EXPECT_EQ(first.result.outcome, Outcome::kCompleted) << first.result.reason;
}

}  // namespace
}  // namespace garcia::episode
