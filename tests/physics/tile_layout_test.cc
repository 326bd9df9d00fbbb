#include "physics/tile_layout.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace garcia {
namespace {

maps::GridSpec open_grid(int rows, int cols) {  // 0.5 m cells centred on the origin
  maps::GridSpec g;
  g.rows = rows;
  g.cols = cols;
  g.square = 0.5;
  g.origin_x = -cols * 0.25;
  g.origin_y = rows * 0.25;
  return g;
}

TEST(TileLayout, CutsTheMapIntoEqualRectanglesCountedFromTheSouthWest) {
  const TileLayout l(open_grid(8, 16), 4, 2);  // 8 x 4 m
  EXPECT_EQ(l.count(), 8);
  const TileRect r0 = l.rect(0), r7 = l.rect(7);
  EXPECT_DOUBLE_EQ(r0.x0, -4.0);
  EXPECT_DOUBLE_EQ(r0.x1, -2.0);
  EXPECT_DOUBLE_EQ(r0.y0, -2.0);
  EXPECT_DOUBLE_EQ(r0.y1, 0.0);
  EXPECT_DOUBLE_EQ(r7.x0, 2.0);
  EXPECT_DOUBLE_EQ(r7.y1, 2.0);
  EXPECT_EQ(l.tile_of(-3.9, -1.9), 0);
  EXPECT_EQ(l.tile_of(3.9, 1.9), 7);
  EXPECT_EQ(l.tile_of(-1.0, 0.5), 5);  // column 1, row 1
}

TEST(TileLayout, PointsOffTheMapBelongToTheNearestEdgeTile) {
  const TileLayout l(open_grid(4, 4), 2, 2);
  EXPECT_EQ(l.tile_of(-50, -50), 0);
  EXPECT_EQ(l.tile_of(50, 50), 3);
  EXPECT_EQ(l.tile_of(50, -50), 1);
}

TEST(TileLayout, DistanceIsZeroInsideAndEuclideanOutside) {
  const TileLayout l(open_grid(4, 4), 2, 1);  // tiles [-1, 0] and [0, 1] in x
  EXPECT_DOUBLE_EQ(l.distance(0, -0.5, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(l.distance(0, 0.3, 0.0), 0.3);
  EXPECT_NEAR(l.distance(0, 0.3, 1.4), std::hypot(0.3, 0.4), 1e-12);
}

TEST(TileLayout, ParsesColumnsByRowsOneAndAuto) {
  const maps::GridSpec g = open_grid(64, 64);  // 32 x 32 m
  EXPECT_EQ(TileLayout::parse("4x2", g, 10).nx(), 4);
  EXPECT_EQ(TileLayout::parse("4x2", g, 10).ny(), 2);
  EXPECT_EQ(TileLayout::parse("1", g, 1000).count(), 1);
  EXPECT_EQ(TileLayout::parse("auto", g, 50).count(), 1) << "a small team stays in one model";
  EXPECT_EQ(TileLayout::parse("auto", g, 200).count(), 1) << "200 robots fit one model";
  EXPECT_GT(TileLayout::parse("auto", g, 201).count(), 1);
  const TileLayout a = TileLayout::parse("auto", g, 1000);
  EXPECT_GE(a.count(), 1000 / 80);
  EXPECT_EQ(a.nx(), a.ny()) << "a square map gets square tiles";
  for (const char* bad : {"", "4", "x4", "4x", "4x4x", "0x2", "2x-1", "65x1", "four"}) {
    EXPECT_THROW(TileLayout::parse(bad, g, 10), std::invalid_argument) << bad;
  }
}

TEST(TileLayout, AutomaticTilesAreNotNarrowerThanTheMinimum) {
  const TileLayout l = TileLayout::automatic(open_grid(8, 8), 1000, 80, 3.0);  // 4 x 4 m
  EXPECT_EQ(l.count(), 1) << "a 4 m map holds one 3 m tile, whatever the team";
}

}  // namespace
}  // namespace garcia
