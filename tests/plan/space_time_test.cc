#include "plan/space_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plan/planner.h"
#include "physics/motion_profile.h"

namespace garcia::plan {
namespace {

TEST(MotionTiming, DurationsFollowTheTrapezoidalProfile) {
  const MotionTiming m(0.5, 0.2, 0.5, 0.25);
  EXPECT_NEAR(m.move_seconds(0.5), MotionProfile(0.5, 0.2, 0.5).duration(), 1e-12);
  EXPECT_NEAR(m.move_seconds(0.5), 2.9, 1e-9);  // 0.4 s up, 2.1 s cruise, 0.4 s down
  EXPECT_NEAR(m.pivot_seconds(-std::numbers::pi),
              MotionProfile(std::numbers::pi * kPivotMetresPerRadian, 0.2, 0.5).duration(), 1e-12);
  EXPECT_EQ(m.slots(2.9), 12);
  EXPECT_EQ(m.slots(3.0), 12);
  EXPECT_EQ(m.slots(0), 0);
}

TEST(MotionTiming, RunCoversEachCellWhileTheCentreIsWithinOneStep) {
  const MotionTiming m(0.5, 0.2, 0.5, 0.25);
  const RunSpan& s = m.run(3, false);  // 1.5 m: 0.4 + 7.1 + 0.4 = 7.9 s -> 32 slots
  EXPECT_EQ(s.slots, 32);
  ASSERT_EQ(s.cell.size(), 4u);
  EXPECT_EQ(s.cell[0].first, 0);
  EXPECT_EQ(s.cell[3].second, 32);
  for (size_t j = 1; j < s.cell.size(); ++j) {
    EXPECT_LT(s.cell[j].first, s.cell[j - 1].second) << "consecutive cells overlap in time";
    EXPECT_GE(s.cell[j].first, s.cell[j - 1].first);
  }
  // Cell 1 is covered until the centre is one step past it (1.0 m): 0.4 + (1.0 - 0.04) / 0.2.
  EXPECT_EQ(s.cell[1].second, static_cast<int>(std::ceil((0.4 + 0.96 / 0.2) / 0.25 - 1e-9)));
  EXPECT_EQ(&m.run(3, false), &s) << "cached";
}

TEST(MotionTiming, DiagonalsCoverTheirSideCells) {
  const MotionTiming m(0.5, 0.2, 0.5, 0.25);
  TimedAction a;
  a.kind = TimedAction::Kind::kMove;
  a.from = {2, 2};
  a.heading = 1;  // NE
  a.cells = 1;
  a.begin = 4;
  a.end = 4 + m.run(1, true).slots;
  const auto c = m.covered(a);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].cell, (Cell{2, 2}));
  EXPECT_EQ(c[1].cell, (Cell{1, 2}));
  EXPECT_EQ(c[2].cell, (Cell{2, 3}));
  EXPECT_EQ(c[3].cell, (Cell{1, 3}));
  for (const auto& x : c) {
    EXPECT_EQ(x.begin, 4);
    EXPECT_EQ(x.end, a.end);
  }
  TimedAction w;
  w.from = {0, 0};
  w.begin = 1;
  w.end = 3;
  ASSERT_EQ(m.covered(w).size(), 1u);
  EXPECT_EQ(m.covered(w)[0].end, 3);
}

}  // namespace
}  // namespace garcia::plan
