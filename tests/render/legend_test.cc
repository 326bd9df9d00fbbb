// The legend (src/render/legend.*) on a real OSMesa render: a small team's list of names as
// before; a team too large for that list gets a table of numbers that lists every robot inside
// the picture (under the map on a tall picture, at the right on a wide one), swatches in the
// robots' colours, clear of the map; a team too large even for the table shows its first
// robots and "+N".
#include "render/legend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <tuple>

#include "render/path_overlay.h"
#include "render/top_down_renderer.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

bool inside(const PixelRect& in, const PixelRect& out) {
  return in.x >= out.x && in.y >= out.y && in.x + in.width <= out.x + out.width &&
         in.y + in.height <= out.y + out.height;
}

bool disjoint(const PixelRect& a, const PixelRect& b) {
  return a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y ||
         b.y + b.height <= a.y;
}

// Dark (text) pixels in the rectangle.
int dark_pixels(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      const Rgb8 c = img.at(x, y);
      n += c[0] < 90 && c[1] < 90 && c[2] < 90;
    }
  }
  return n;
}

class LegendTest : public testing::TestModelTest {};

TEST_F(LegendTest, ASmallTeamKeepsItsListOfNames) {
  TopDownRenderer r(model_, RenderOptions{.size = {800, 960}});
  const RenderedFrame f = r.render(testing::test_scene());
  EXPECT_EQ(f.layout.legend.y, f.layout.title.height) << "a panel at the right";
  EXPECT_EQ(f.layout.legend.x + f.layout.legend.width, 800);
  for (const PixelRect& sw : f.legend_swatches) EXPECT_GT(sw.width, 0);
}

TEST_F(LegendTest, ACrowdIsListedWholeInATableInsideThePicture) {
  for (auto [n, size, bottom] :
       {std::tuple{100, ImageSize{800, 960}, true}, std::tuple{100, ImageSize{1280, 960}, false},
        std::tuple{200, ImageSize{800, 960}, true}, std::tuple{60, ImageSize{640, 480}, false},
        std::tuple{40, ImageSize{1280, 960}, false}}) {
    TopDownRenderer r(model_, RenderOptions{.size = size});
    const PathScene scene = testing::crowd_scene(n, 40, 40, 7);
    const RenderedFrame f = r.render(scene);
    const PixelRect& L = f.layout.legend;
    const std::string what = std::to_string(n) + " robots at " + std::to_string(size.width) + "x" +
                             std::to_string(size.height);
    EXPECT_TRUE(inside(L, {0, 0, size.width, size.height})) << what;
    EXPECT_EQ(L.y > f.layout.grid.y, bottom) << what << ": legend under the map or beside it";
    EXPECT_TRUE(disjoint(L, f.layout.grid)) << what << ": legend over the map";
    ASSERT_EQ(f.legend_swatches.size(), scene.robots.size());
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      const PixelRect& sw = f.legend_swatches[i];
      ASSERT_GT(sw.width, 0) << what << ": robot " << i << " is not listed";
      EXPECT_TRUE(inside(sw, L)) << what << ": swatch " << i << " outside the legend";
      EXPECT_EQ(f.image.at(sw.x + sw.width / 2, sw.y + sw.height / 2), f.robot_colours[i]);
      // Its number right of the swatch: dark pixels (a "1" at the 100% font has 8).
      EXPECT_GT(
          dark_pixels(f.image, sw.x + sw.width + 1, sw.y, sw.x + 3 * sw.width, sw.y + sw.height), 4)
          << what << ": no number beside swatch " << i;
      for (std::size_t j = 0; j < i; ++j) {
        ASSERT_TRUE(disjoint(sw, f.legend_swatches[j])) << what << ": swatches " << i << ", " << j;
      }
    }
    // The title row's text ends inside the panel, clear of its right edge.
    const PixelRect& top = f.legend_swatches.front();
    EXPECT_EQ(dark_pixels(f.image, L.x + L.width - 4, L.y, L.x + L.width, top.y - 1), 0)
        << what << ": the title runs to the edge";
    // The table's right column of text ends inside the picture: the widest number fits.
    int right = 0;
    for (const PixelRect& sw : f.legend_swatches) right = std::max(right, sw.x + sw.width);
    EXPECT_LT(right + 2 * f.legend_swatches.back().width, L.x + L.width) << what;
  }
}

TEST_F(LegendTest, ATeamTooLargeForTheTableShowsItsFirstRobotsAndHowManyMore) {
  TopDownRenderer r(model_, RenderOptions{.size = {640, 480}});
  const PathScene scene = testing::crowd_scene(600, 40, 40, 3);
  const RenderedFrame f = r.render(scene);
  std::size_t shown = 0;
  for (const PixelRect& sw : f.legend_swatches) shown += sw.width > 0 ? 1 : 0;
  EXPECT_GT(shown, 50u);
  EXPECT_LT(shown, scene.robots.size());
  for (std::size_t i = 0; i < shown; ++i) {
    ASSERT_GT(f.legend_swatches[i].width, 0) << "the shown robots are the first ones";
    EXPECT_TRUE(inside(f.legend_swatches[i], f.layout.legend));
  }
  // "+N" in the cell after the last shown: the table fills column by column.
  const PixelRect& first = f.legend_swatches[0];
  std::size_t rows = 0;
  while (rows < shown && f.legend_swatches[rows].x == first.x) ++rows;
  ASSERT_LT(rows, shown) << "a one-column table";
  const int pitch = f.legend_swatches[1].y - first.y;
  const int cell_w = f.legend_swatches[rows].x - first.x;
  const int x = first.x + static_cast<int>(shown / rows) * cell_w;
  const int y = first.y + static_cast<int>(shown % rows) * pitch;
  const int dark = dark_pixels(f.image, x, y, x + cell_w, y + pitch);
  EXPECT_GT(dark, 8) << "no '+N' entry";
}

}  // namespace
}  // namespace garcia::render
