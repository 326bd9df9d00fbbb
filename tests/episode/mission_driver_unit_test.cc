// MissionDriver's round and interrupt rules (src/episode/mission_driver.*) fed hand-made ticks:
// no physics, no sockets. When does the host get a round (TAR + BEGIN), when a STOP (on-change),
// and what counts as an interruption.
#include <gtest/gtest.h>

#include "episode/mission_driver.h"

namespace garcia::episode {
namespace {

using agents::AgentPhase;

// Two robots on the thesis map, targets (1, 2) and (3, 3) at 0 and (5, 5) appearing at 20 s.
Scenario two_robots(Replan replan, double service_s = 0) {
  Scenario s;
  s.robots = {{9, 0}, {9, 7}};
  s.targets = {{1, 2}, {3, 3}, {5, 5}};
  s.timing = {{0, service_s}, {0, service_s}, {20, service_s}};
  s.mission.replan = replan;
  return s;
}

// A robot far from every target that has ended `decisions` decisions.
RobotTick away(int decisions) {
  RobotTick t;
  t.truth = {0, 0};
  t.decisions = decisions;
  return t;
}

class Driver {
 public:
  explicit Driver(const Scenario& s) : d_(s, grid_) {}
  // One tick at `now` with both robots as given.
  void tick(double now, RobotTick a, RobotTick b, AgentPhase pa, AgentPhase pb) {
    d_.on_tick(now, {a, b}, {pa, pb});
  }
  MissionDriver& operator*() { return d_; }
  MissionDriver* operator->() { return &d_; }
  const maps::GridSpec& grid() const { return grid_; }

 private:
  maps::GridSpec grid_;  // the thesis map
  MissionDriver d_;
};

TEST(MissionDriverRules, OnChangeStopsADrivingTeamWhenATargetAppearsThenRoundsOnceIdle) {
  Driver d(two_robots(Replan::kOnChange));
  // The first round (the host's script) is running: both robots drive.
  d.tick(10, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_FALSE(d->take_stop());
  EXPECT_FALSE(d->take_round());
  // Target 2 appears at 20 s while both drive: one STOP, one interruption.
  d.tick(20, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_TRUE(d->take_stop());
  EXPECT_FALSE(d->take_stop());  // taken once
  EXPECT_EQ(d->interruptions(), 1);
  EXPECT_FALSE(d->take_round());  // not while they still drive
  // One robot has stopped, the other still brakes: no round yet, no second STOP.
  d.tick(20.1, away(1), away(0), AgentPhase::kIdle, AgentPhase::kStopping);
  EXPECT_FALSE(d->take_round());
  EXPECT_FALSE(d->take_stop());
  // Both idle, each with its stopped decision ended: a round with every open target.
  d.tick(20.2, away(1), away(1), AgentPhase::kIdle, AgentPhase::kIdle);
  EXPECT_FALSE(d->take_stop());
  const auto round = d->take_round();
  ASSERT_TRUE(round);
  EXPECT_EQ(*round, (std::vector<Cell>{{1, 2}, {3, 3}, {5, 5}}));
  EXPECT_EQ(d->interruptions(), 1);
}

TEST(MissionDriverRules, OnIdleNeverStopsTheTeam) {
  Driver d(two_robots(Replan::kOnIdle));
  d.tick(20, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_FALSE(d->take_stop());
  EXPECT_FALSE(d->take_round());
  d.tick(30, away(1), away(1), AgentPhase::kIdle, AgentPhase::kIdle);
  EXPECT_FALSE(d->take_stop());
  EXPECT_TRUE(d->take_round());
  EXPECT_EQ(d->interruptions(), 0);
}

TEST(MissionDriverRules, AChangeWhileTheTeamDecidesStopsItWithoutAnInterruption) {
  EventSpec cancel;
  cancel.at_s = 5;
  cancel.kind = EventKind::kCancel;
  cancel.target = 1;
  Scenario s = two_robots(Replan::kOnChange);
  s.events = {cancel};
  Driver e(s);
  e.tick(5, away(0), away(0), AgentPhase::kWaitPrefs, AgentPhase::kWaitLocations);
  EXPECT_TRUE(e->take_stop());        // nobody moved: the round is simply re-run
  EXPECT_EQ(e->interruptions(), 0);  // no robot was flushed mid-motion
  e.tick(5.1, away(1), away(1), AgentPhase::kIdle, AgentPhase::kIdle);
  const auto round = e->take_round();
  ASSERT_TRUE(round);
  EXPECT_EQ(*round, (std::vector<Cell>{{1, 2}}));  // the cancelled target is gone
}

TEST(MissionDriverRules, AChangeWhenTheTeamIsAtRestIsARoundWithoutAStop) {
  Driver d(two_robots(Replan::kOnChange));
  // Both robots ended the first round and wait; target 2 appears: nothing to stop.
  d.tick(20, away(1), away(1), AgentPhase::kIdle, AgentPhase::kIdle);
  EXPECT_FALSE(d->take_stop());
  const auto round = d->take_round();
  ASSERT_TRUE(round);
  EXPECT_EQ(round->size(), 3u);
  EXPECT_EQ(d->interruptions(), 0);
}

TEST(MissionDriverRules, AServiceInProgressDefersTheStop) {
  Driver d(two_robots(Replan::kOnChange, /*service_s=*/5));
  // Robot 0 ended its motion on target 0 at 18 s and holds it until 23 s; robot 1 drives.
  RobotTick holder = away(1);
  holder.truth = d.grid().cell_center(1, 2);
  holder.last_target = Cell{1, 2};
  holder.last_motion_end_s = 18;
  d.tick(18, holder, away(0), AgentPhase::kIdle, AgentPhase::kMoving);
  d.tick(20, holder, away(0), AgentPhase::kIdle, AgentPhase::kMoving);  // target 2 appears
  EXPECT_FALSE(d->take_stop());  // the service would be cut short
  EXPECT_TRUE(d->service_pending());
  d.tick(23, holder, away(0), AgentPhase::kIdle, AgentPhase::kMoving);  // served at 23 s
  EXPECT_FALSE(d->service_pending());
  EXPECT_TRUE(d->take_stop());  // now the change interrupts robot 1
  EXPECT_EQ(d->interruptions(), 1);
  EXPECT_TRUE(d->tracker().targets()[0].served_s.has_value());
}

TEST(MissionDriverRules, AFailedRobotIsNotWaitedForAndItsFailureIsAChange) {
  Scenario s = two_robots(Replan::kOnChange);
  EventSpec fail;
  fail.at_s = 6;
  fail.kind = EventKind::kFail;
  fail.robot = 1;
  s.events = {fail};
  Driver d(s);
  d.tick(5, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_FALSE(d->take_stop());
  d.tick(6, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_TRUE(d->take_stop());
  // Robot 1 is switched off (its phase is whatever power_off left): only robot 0 is waited for.
  d.tick(6.1, away(1), away(1), AgentPhase::kIdle, AgentPhase::kMoving);
  EXPECT_TRUE(d->take_round());
}

// A failed robot is failed for good (the run need not wait for it) only while no recover event
// for it is still to come; a working robot never is.
TEST(MissionDriverRules, AFailedRobotIsFailedForGoodOnlyWithNoRecoverToCome) {
  Scenario s = two_robots(Replan::kOnIdle);
  EventSpec fail0, fail1, recover1;
  fail0.at_s = 2;
  fail0.kind = EventKind::kFail;
  fail0.robot = 0;
  fail1 = fail0;
  fail1.robot = 1;
  recover1.at_s = 8;
  recover1.kind = EventKind::kRecover;
  recover1.robot = 1;
  s.events = {fail0, fail1, recover1};
  Driver d(s);
  d.tick(1, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_FALSE(d->failed_for_good(0));  // not failed yet
  EXPECT_FALSE(d->failed_for_good(1));
  d.tick(2, away(0), away(0), AgentPhase::kMoving, AgentPhase::kMoving);
  EXPECT_TRUE(d->failed_for_good(0));   // no recover event for robot 0
  EXPECT_FALSE(d->failed_for_good(1));  // its recover at 8 s is still to come
  d.tick(8, away(0), away(0), AgentPhase::kIdle, AgentPhase::kIdle);
  EXPECT_TRUE(d->failed_for_good(0));
  EXPECT_FALSE(d->failed_for_good(1));  // recovered: working again
  EXPECT_FALSE(d->failed_for_good(2));  // no such robot
}

}  // namespace
}  // namespace garcia::episode
