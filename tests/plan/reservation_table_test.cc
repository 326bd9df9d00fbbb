#include "plan/reservation_table.h"

#include <gtest/gtest.h>

namespace garcia::plan {
namespace {

TEST(ReservationTable, ReservationsAreWidenedByTheMargin) {
  ReservationTable t(4, 2);
  t.reserve(1, 10, 12);  // taken [8, 14)
  EXPECT_FALSE(t.free(1, 13, 14));
  EXPECT_FALSE(t.free(1, 7, 9));
  EXPECT_TRUE(t.free(1, 14, 20));
  EXPECT_TRUE(t.free(1, 0, 8));
  EXPECT_TRUE(t.free(0, 10, 12)) << "other cells are untouched";
  EXPECT_EQ(t.last_finite_end(), 14);
  EXPECT_FALSE(t.free_from(1, 13));
  EXPECT_TRUE(t.free_from(1, 14));
  EXPECT_FALSE(t.held(1));
}

TEST(ReservationTable, HoldsLastForEver) {
  ReservationTable t(4, 1);
  t.hold(2, 5);  // taken from 4 on
  EXPECT_TRUE(t.free(2, 0, 4));
  EXPECT_FALSE(t.free(2, 1000000, 1000001));
  EXPECT_FALSE(t.free_from(2, 0));
  EXPECT_TRUE(t.held(2));
  EXPECT_EQ(t.last_finite_end(), 0) << "holds are not finite";
  EXPECT_FALSE(t.free(-1, 0, 1)) << "off the table is never free";
  t.reserve(9, 0, 1);  // ignored, no crash
}

}  // namespace
}  // namespace garcia::plan
