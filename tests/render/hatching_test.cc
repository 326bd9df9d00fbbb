// Tests of src/render/hatching.* through the renderer: the cells a scene marks blocked are
// drawn with diagonal lines in the hatch colour, a free cell and a scene without blocked cells
// have none, and the legend gets a "blocked" key only when there are blocked cells.
#include "render/hatching.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/top_down_renderer.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

// Pixels of colour `c` in the rectangle [u0, u1) x [v0, v1).
int count_color(const Image& img, Rgb8 c, int u0, int v0, int u1, int v1) {
  int n = 0;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) n += img.at(u, v) == c ? 1 : 0;
  }
  return n;
}

struct CellPixels {
  int u0, v0, u1, v1;  // the cell's inside (its border lines left out)
};
CellPixels cell_pixels(const ViewLayout& L, const maps::GridSpec& g, int row, int col) {
  const PixelPoint nw =
      L.view.world_to_pixel(g.origin_x + col * g.square, g.origin_y - row * g.square);
  const double px = g.square * L.view.pixels_per_metre;
  const int in = 4;  // clear of the grid lines
  return {static_cast<int>(nw.u) + in, static_cast<int>(nw.v) + in,
          static_cast<int>(nw.u + px) - in, static_cast<int>(nw.v + px) - in};
}

class HatchingTest : public testing::TestModelTest {
 protected:
  HatchingTest() : TestModelTest(false) {}
  // The test scene without paths (only the grid, targets and legend), and blocked cells.
  RenderedFrame render(const std::vector<BlockedCell>& blocked) {
    RenderOptions o;
    o.size = {800, 640};
    o.draw_model = false;  // only the overlays: the floor is the page colour
    TopDownRenderer r(model_, o);
    PathScene s = testing::test_scene(false);
    for (RobotTrack& t : s.robots) t.samples.clear();
    s.blocked = blocked;
    options_ = r.options();
    return r.render(s, data_);
  }

  RenderOptions options_;
};

TEST_F(HatchingTest, BlockedCellsAreHatchedAndFreeCellsAreNot) {
  const maps::GridSpec g = testing::test_grid();
  const RenderedFrame f = render({{0, 0}, {3, 4}});
  const Rgb8 hatch = options_.hatch;
  for (const auto& [row, col] : {std::pair{0, 0}, std::pair{3, 4}}) {
    const CellPixels c = cell_pixels(f.layout, g, row, col);
    const int area = (c.u1 - c.u0) * (c.v1 - c.v0);
    const int dark = count_color(f.image, hatch, c.u0, c.v0, c.u1, c.v1);
    // Lines, not a fill: a good part of the cell, well short of all of it.
    EXPECT_GT(dark, area / 10) << row << "," << col;
    EXPECT_LT(dark, area / 2) << row << "," << col;
    // Diagonal: along a row of pixels the lines come and go several times.
    int changes = 0;
    const int v = (c.v0 + c.v1) / 2;
    for (int u = c.u0 + 1; u < c.u1; ++u) {
      changes += (f.image.at(u, v) == hatch) != (f.image.at(u - 1, v) == hatch) ? 1 : 0;
    }
    EXPECT_GE(changes, 6) << row << "," << col;
  }
  // A free neighbour and a free cell far away: none of the hatch colour.
  for (const auto& [row, col] : {std::pair{0, 1}, std::pair{6, 8}}) {
    const CellPixels c = cell_pixels(f.layout, g, row, col);
    EXPECT_EQ(count_color(f.image, hatch, c.u0, c.v0, c.u1, c.v1), 0) << row << "," << col;
  }
  // The legend has a hatched key.
  const PixelRect& L = f.layout.legend;
  EXPECT_GT(count_color(f.image, hatch, L.x, L.y, L.x + L.width, L.y + L.height), 0);
}

TEST_F(HatchingTest, AFreeArenaHasNoHatching) {
  const RenderedFrame f = render({});
  EXPECT_EQ(count_color(f.image, options_.hatch, 0, 0, f.image.width, f.image.height), 0);
}

TEST_F(HatchingTest, ABlockedCellOutsideTheGridIsRefused) {
  EXPECT_THROW(render({{8, 0}}), std::invalid_argument);
}

TEST(Hatching, SpacingAndWidthFollowTheCellSize) {
  EXPECT_EQ(hatch_spacing_px(12), 7.0);  // never closer than 7 px
  EXPECT_EQ(hatch_spacing_px(60), 12.0);
  EXPECT_GE(hatch_width_px(10), 1.5);
  EXPECT_LT(hatch_width_px(60), hatch_spacing_px(60));
}

}  // namespace
}  // namespace garcia::render
