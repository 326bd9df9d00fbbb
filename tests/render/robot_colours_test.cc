// Robot colours (src/render/robot_colours.*): CIE76 against known values, small teams keeping
// the palette, and in a 100-robot crowd every pair a reader could confuse (neighbours in the
// legend, starts or ends within three cells) separated by a clear CIE76 distance, where the
// plain palette of the index is not.
#include "render/robot_colours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>

#include "render/top_down_renderer.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

// Cell (row, col) of a world point on the scene's grid.
std::pair<int, int> cell_of(const PathScene& s, const PoseSample& p) {
  return {static_cast<int>(std::floor((s.grid.origin_y - p.y) / s.grid.square)),
          static_cast<int>(std::floor((p.x - s.grid.origin_x) / s.grid.square))};
}

bool within3(std::pair<int, int> a, std::pair<int, int> b) {
  return std::abs(a.first - b.first) <= 3 && std::abs(a.second - b.second) <= 3;
}

// The smallest CIE76 distance between robots a reader could confuse, by this test's own
// measure: consecutive numbers, or starts or ends within three cells of each other.
double smallest_neighbour_gap(const PathScene& s, const std::vector<Rgb8>& col) {
  double smallest = 1e9;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < s.robots.size(); ++j) {
      const auto& a = s.robots[i].samples;
      const auto& b = s.robots[j].samples;
      const bool near = j == i + 1 || within3(cell_of(s, a.front()), cell_of(s, b.front())) ||
                        within3(cell_of(s, a.back()), cell_of(s, b.back()));
      if (near) smallest = std::min(smallest, delta_e76(col[i], col[j]));
    }
  }
  return smallest;
}

TEST(RobotColours, Cie76MatchesKnownValues) {
  EXPECT_NEAR(delta_e76({0, 0, 0}, {255, 255, 255}), 100.0, 0.05);
  EXPECT_NEAR(delta_e76({255, 0, 0}, {255, 0, 0}), 0.0, 1e-12);
  // sRGB red is L* 53.24, a* 80.09, b* 67.20: its distance to black.
  EXPECT_NEAR(delta_e76({255, 0, 0}, {0, 0, 0}),
              std::sqrt(53.24 * 53.24 + 80.09 * 80.09 + 67.20 * 67.20), 0.1);
}

TEST(RobotColours, ASmallTeamKeepsThePaletteAndTracksKeepTheirOwn) {
  PathScene s = testing::test_scene(false);
  std::vector<Rgb8> c = robot_colours(s);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i], palette_color(static_cast<int>(i)));
  PathScene crowd = testing::crowd_scene(60, 30, 30, 5);
  crowd.robots[7].color = Rgb8{1, 2, 3};
  c = robot_colours(crowd);
  EXPECT_EQ(c[7], (Rgb8{1, 2, 3}));
}

TEST(RobotColours, NeighboursInACrowdAreClearlyApartAndEveryColourIsDistinct) {
  // CIE76 25 is clearly different side by side (measured: 30.5 and 32.1 at 100 robots, 20.8
  // at 200, where the index palette gives 2.8, 4.9 and 0.7).
  for (auto [n, seed, least] :
       {std::tuple{100, 7u, 25.0}, std::tuple{100, 11u, 25.0}, std::tuple{200, 7u, 18.0}}) {
    const PathScene s = testing::crowd_scene(n, 40, 40, seed);
    const std::vector<Rgb8> mine = robot_colours(s);
    std::vector<Rgb8> plain;
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      plain.push_back(palette_color(static_cast<int>(i)));
    const double gap = smallest_neighbour_gap(s, mine);
    EXPECT_GE(gap, least) << n << " robots, seed " << seed;
    // The measure can fail: the index palette alone does not pass it on the same scene.
    EXPECT_LT(smallest_neighbour_gap(s, plain), least) << n << " robots, seed " << seed;
    EXPECT_EQ(std::set<Rgb8>(mine.begin(), mine.end()).size(), mine.size());
    // Off the renderer's greys (grid lines, target rings, text) too.
    for (const Rgb8& c : mine) {
      for (Rgb8 grey :
           {Rgb8{90, 90, 90}, Rgb8{25, 25, 25}, Rgb8{20, 20, 20}, Rgb8{150, 150, 150}}) {
        EXPECT_GE(delta_e76(c, grey), 25.0);
      }
    }
  }
}

class CrowdColoursTest : public testing::TestModelTest {};

TEST_F(CrowdColoursTest, ThePathsAreDrawnInTheAssignedColours) {
  TopDownRenderer r(model_, RenderOptions{.size = {800, 960}});
  const PathScene s = testing::crowd_scene(100, 40, 40, 7);
  const RenderedFrame f = r.render(s);
  ASSERT_EQ(f.robot_colours, robot_colours(s));
  ASSERT_EQ(f.legend_swatches.size(), s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const PixelRect& sw = f.legend_swatches[i];
    ASSERT_GT(sw.width, 0) << "robot " << i << " has no legend entry";
    EXPECT_EQ(f.image.at(sw.x + sw.width / 2, sw.y + sw.height / 2), f.robot_colours[i]);
  }
}

}  // namespace
}  // namespace garcia::render
