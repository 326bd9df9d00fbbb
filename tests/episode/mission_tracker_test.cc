// Tests of src/episode/mission_tracker.*: when a target counts as served (ground truth within
// the serve radius after the motion ended, for service_s), appearing and cancelled targets.
#include "episode/mission_tracker.h"

#include <gtest/gtest.h>

#include "episode/default_scenario.h"

namespace garcia::episode {
namespace {

// Two robots, targets (1, 2) and (3, 7) on the thesis map (0.5 m cells).
Scenario two_targets() {
  Scenario s = default_scenario();
  s.robots.resize(2);
  s.targets = {{1, 2}, {3, 7}};
  s.timing = {{0, 0}, {0, 0}};
  return s;
}

const maps::GridSpec kGrid{};

maps::Point2 centre(Cell c) {
  return kGrid.cell_center(c.row, c.col);
}

RobotTick at(maps::Point2 p, int decisions, std::optional<Cell> target, double end_s, bool moving) {
  RobotTick t;
  t.truth = p;
  t.decisions = decisions;
  t.last_target = target;
  t.last_motion_end_s = end_s;
  t.moving = moving;
  return t;
}

TEST(MissionTracker, ServedWhenTheMotionEndsInsideTheRadius) {
  const Scenario s = two_targets();
  MissionTracker m(s, kGrid);
  EXPECT_EQ(m.open_targets(0), (std::vector<int>{0, 1}));
  const RobotTick far = at({0, 0}, 0, std::nullopt, -1, false);
  // Robot 0 drives (moving), then ends 5 cm off the centre of target 0.
  maps::Point2 p = centre({1, 2});
  m.update(5.0, {at({p.x, p.y - 0.3}, 0, std::nullopt, -1, true), far});
  EXPECT_FALSE(m.targets()[0].served_s.has_value());
  m.update(8.0, {at({p.x + 0.05, p.y}, 1, Cell{1, 2}, 7.95, false), far});
  ASSERT_TRUE(m.targets()[0].served_s.has_value());
  EXPECT_DOUBLE_EQ(*m.targets()[0].served_s, 7.95);
  EXPECT_EQ(m.targets()[0].served_by, 0);
  EXPECT_EQ(m.open_targets(8.0), (std::vector<int>{1}));
  EXPECT_FALSE(m.all_done());
  EXPECT_NE(m.describe_open().find("1 (3, 7)"), std::string::npos) << m.describe_open();
}

TEST(MissionTracker, EndingOutsideTheRadiusLeavesItOpen) {
  const Scenario s = two_targets();
  MissionTracker m(s, kGrid);
  const maps::Point2 p = centre({3, 7});
  const RobotTick far = at({0, 0}, 0, std::nullopt, -1, false);
  m.update(9.0, {far, at({p.x, p.y + 0.12}, 1, Cell{3, 7}, 9.0, false)});  // 12 cm > 10 cm
  EXPECT_FALSE(m.targets()[1].served_s.has_value());
  // Staying there does not serve it later either: the drive that ended outside is over.
  m.update(9.5, {far, at({p.x, p.y + 0.12}, 1, Cell{3, 7}, 9.0, false)});
  m.update(9.6, {far, at({p.x, p.y}, 1, Cell{3, 7}, 9.0, false)});
  EXPECT_FALSE(m.targets()[1].served_s.has_value());
  EXPECT_EQ(m.open_targets(10), (std::vector<int>{0, 1}));
  // A later decision that ends on it does.
  m.update(20.0, {far, at({p.x, p.y}, 2, Cell{3, 7}, 19.5, false)});
  ASSERT_TRUE(m.targets()[1].served_s.has_value());
  EXPECT_DOUBLE_EQ(*m.targets()[1].served_s, 19.5);
}

TEST(MissionTracker, ServiceTimeMustBeHeldOnTheCell) {
  Scenario s = two_targets();
  s.timing[0].service_s = 2.0;
  MissionTracker m(s, kGrid);
  const maps::Point2 p = centre({1, 2});
  const RobotTick far = at({0, 0}, 0, std::nullopt, -1, false);
  m.update(10.0, {at(p, 1, Cell{1, 2}, 10.0, false), far});
  EXPECT_TRUE(m.service_pending());
  m.update(11.0, {at(p, 1, Cell{1, 2}, 10.0, false), far});
  EXPECT_FALSE(m.targets()[0].served_s.has_value());
  m.update(12.0, {at(p, 1, Cell{1, 2}, 10.0, false), far});
  ASSERT_TRUE(m.targets()[0].served_s.has_value());
  EXPECT_DOUBLE_EQ(*m.targets()[0].served_s, 12.0);
  EXPECT_FALSE(m.service_pending());
  // A robot pushed off before its service is done has not served its target.
  MissionTracker pushed(s, kGrid);
  pushed.update(10.0, {at(p, 1, Cell{1, 2}, 10.0, false), far});
  pushed.update(11.0, {at({p.x + 0.2, p.y}, 1, Cell{1, 2}, 10.0, false), far});
  pushed.update(12.5, {at(p, 1, Cell{1, 2}, 10.0, false), far});
  EXPECT_FALSE(pushed.targets()[0].served_s.has_value());
  EXPECT_FALSE(pushed.service_pending());
}

TEST(MissionTracker, AppearingCancelledAndServedOnce) {
  Scenario s = two_targets();
  s.timing[1].appear_s = 30;
  MissionTracker m(s, kGrid);
  EXPECT_EQ(m.open_targets(29.99), (std::vector<int>{0}));
  EXPECT_EQ(m.open_targets(30), (std::vector<int>{0, 1}));
  m.cancel(1, 31);
  EXPECT_EQ(m.open_targets(40), (std::vector<int>{0}));
  ASSERT_TRUE(m.targets()[1].cancelled_s.has_value());
  // Two robots end on target 0: the first serves it, the second does not serve it again.
  const maps::Point2 p = centre({1, 2});
  m.update(50,
           {at(p, 1, Cell{1, 2}, 49, false), at({p.x + 0.05, p.y}, 1, Cell{1, 2}, 49.5, false)});
  EXPECT_EQ(m.targets()[0].served_by, 0);
  EXPECT_DOUBLE_EQ(*m.targets()[0].served_s, 49);
  EXPECT_TRUE(m.all_done());
  EXPECT_EQ(m.describe_open(), "no target open");
  // A served target is not cancelled afterwards.
  m.cancel(0, 60);
  EXPECT_FALSE(m.targets()[0].cancelled_s.has_value());
  EXPECT_EQ(m.index_of({3, 7}), 1);
  EXPECT_EQ(m.index_of({0, 0}), -1);
}

}  // namespace
}  // namespace garcia::episode
