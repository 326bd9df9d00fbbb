// The layout: the grid fits the free area (beside a legend panel or above a legend strip) at a
// uniform scale, North up, and the mapping is exact and invertible.
#include "render/view_layout.h"

#include <gtest/gtest.h>

namespace garcia::render {
namespace {

TEST(ViewLayout, GridFitsBesideTheLegendAndBelowTheTitle) {
  const maps::GridSpec g{8, 10, 0.5, -2.5, 2.0};
  const ViewLayout L = compute_layout({1280, 960}, g, 300, 40, 30.0);
  EXPECT_EQ(L.legend.x, 980);
  EXPECT_EQ(L.legend.width, 300);
  EXPECT_EQ(L.title.height, 40);
  // Width-limited: (980 - 60) px for 5 m.
  EXPECT_DOUBLE_EQ(L.view.pixels_per_metre, 920.0 / 5.0);
  const PixelPoint nw = L.view.world_to_pixel(g.origin_x, g.origin_y);
  const PixelPoint se = L.view.world_to_pixel(g.origin_x + 5.0, g.origin_y - 4.0);
  EXPECT_DOUBLE_EQ(nw.u, 30.0);
  EXPECT_DOUBLE_EQ(se.u, 950.0);
  EXPECT_NEAR((nw.v + se.v) / 2.0, 40 + (960 - 40) / 2.0, 1e-9);  // centred vertically
  EXPECT_LT(nw.v, se.v);                                          // North is up
  EXPECT_TRUE(L.grid.contains(nw.u, nw.v));
  EXPECT_TRUE(L.grid.contains(se.u - 0.01, se.v - 0.01));
}

TEST(ViewLayout, ALegendStripAtTheBottomTakesTheWidthAndLeavesTheMapAbove) {
  const maps::GridSpec g{40, 40, 0.25, 0.0, 0.0};  // 10 m square
  const ViewLayout L = compute_layout({800, 960}, g, 999, 40, 30.0, 300);
  EXPECT_EQ(L.legend.x, 0);
  EXPECT_EQ(L.legend.y, 660);
  EXPECT_EQ(L.legend.width, 800);
  EXPECT_EQ(L.legend.height, 300);
  // Height-limited: (960 - 40 - 300 - 60) px for 10 m; the grid ends above the strip.
  EXPECT_DOUBLE_EQ(L.view.pixels_per_metre, 560.0 / 10.0);
  EXPECT_LE(L.grid.y + L.grid.height, 660 - 30);
  EXPECT_GE(L.grid.y, 40 + 30);
  // A strip taller than half of what the title leaves is cut to that half.
  EXPECT_EQ(compute_layout({800, 960}, g, 0, 40, 30.0, 900).legend.height, 460);
}

TEST(ViewLayout, PixelToWorldInvertsWorldToPixel) {
  const ViewLayout L = compute_layout({640, 480}, {3, 7, 0.61, 1.0, -2.0}, 0, 0, 10.0);
  for (double x : {-1.0, 0.3, 4.2}) {
    for (double y : {-3.0, 0.0, 2.5}) {
      const PixelPoint p = L.view.world_to_pixel(x, y);
      EXPECT_NEAR(L.view.pixel_to_world_x(p.u), x, 1e-12);
      EXPECT_NEAR(L.view.pixel_to_world_y(p.v), y, 1e-12);
    }
  }
  EXPECT_EQ(L.legend.width, 0);
}

}  // namespace
}  // namespace garcia::render
