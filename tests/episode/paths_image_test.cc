// Tests of src/episode/paths_image.*: paths.png shows each robot's path in its own colour and
// the background elsewhere (synthetic trajectories on the default scenario's arena).
#include "episode/paths_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "episode/arena_occupancy.h"
#include "episode/default_scenario.h"
#include "physics/scene_builder.h"
#include "render/png_io.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

bool close(const render::Rgb8& a, const render::Rgb8& b, int tol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(int{a[static_cast<std::size_t>(k)]} - int{b[static_cast<std::size_t>(k)]}) > tol)
      return false;
  }
  return true;
}

// Does any pixel within `r` pixels of (u, v) have colour c?
bool colour_near(const render::Image& img, render::PixelPoint p, const render::Rgb8& c, int r) {
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      const int u = static_cast<int>(std::floor(p.u)) + du;
      const int v = static_cast<int>(std::floor(p.v)) + dv;
      if (u >= 0 && v >= 0 && u < img.width && v < img.height && close(img.at(u, v), c, 40))
        return true;
    }
  }
  return false;
}

TEST(PathsImage, EachPathHasItsColourAndTheBackgroundIsElsewhere) {
  testing::install_warning_recorder();
  const int warnings = testing::g_mujoco_warnings.load();
  TempDir tmp("paths");
  Scenario s = default_scenario();  // robots on row 9 in columns 1, 4, 6
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  // Robot i drives North along its column from row 9 to row 3 (5 cm steps, 0.1 s apart).
  std::vector<TrajectorySample> samples;
  for (int i = 0; i < 3; ++i) {
    const Cell start = s.robots[static_cast<std::size_t>(i)].cell;
    const double x = grid.cell_center_x(start.col);
    const double y0 = grid.cell_center_y(9), y1 = grid.cell_center_y(3);
    for (int k = 0; k <= 60; ++k) {
      const double y = y0 + (y1 - y0) * k / 60.0;
      samples.push_back({0.1 * k, i, x, y, M_PI / 2, x, y, M_PI / 2});
    }
  }
  const std::string png = tmp.file("paths.png");
  const render::ViewLayout layout = write_paths_png(s, samples, png).layout;
  const render::Image img = render::read_png(png);
  ASSERT_EQ(img.width, s.outputs.image_width);
  ASSERT_EQ(img.height, s.outputs.image_height);
  // The background: the floor at the centre of an empty cell (row 0, col 5).
  const render::PixelPoint empty =
      layout.view.world_to_pixel(grid.cell_center_x(5), grid.cell_center_y(0));
  const render::Rgb8 background = img.at(static_cast<int>(empty.u), static_cast<int>(empty.v));
  for (int i = 0; i < 3; ++i) {
    const render::Rgb8 colour = render::palette_color(i);
    const double x = grid.cell_center_x(s.robots[static_cast<std::size_t>(i)].cell.col);
    // Along the middle of the path (rows 8.5 .. 4.5: clear of the start and end markers).
    for (double row = 8.5; row >= 4.5; row -= 0.25) {
      const double y = grid.origin_y - (row + 0.5) * grid.square;
      const render::PixelPoint p = layout.view.world_to_pixel(x, y);
      EXPECT_TRUE(colour_near(img, p, colour, 1)) << "robot " << i << " path colour missing at row "
                                                  << row << " (pixel " << p.u << ", " << p.v << ")";
    }
    // A quarter cell beside the path at the centres of rows 8 and 7 (no path, grid line, marker
    // or target there): the background.
    for (int row = 8; row >= 7; --row) {
      const double y = grid.origin_y - (row + 0.5) * grid.square;
      const render::PixelPoint p = layout.view.world_to_pixel(x + 0.5 * grid.square * 0.5, y);
      EXPECT_TRUE(close(img.at(static_cast<int>(p.u), static_cast<int>(p.v)), background, 12))
          << "not the background beside robot " << i << "'s path at row " << row;
      for (int k = 0; k < 3; ++k) {
        EXPECT_FALSE(colour_near(img, p, render::palette_color(k), 0))
            << "robot " << k << "'s colour off its path at row " << row;
      }
    }
  }
  EXPECT_EQ(testing::g_mujoco_warnings.load(), warnings);
}

}  // namespace
}  // namespace garcia::episode

namespace garcia::episode {
namespace {

TEST(PathsImage, TheTitleSaysWhatRan) {
  Scenario s = default_scenario();
  s.seed = 42;
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  // The default scenario leaves the planner to the arena: on the thesis map, thesis-grid.
  const auto map = arena_occupancy(s.arena, default_models_dir());
  const render::PathScene scene = make_path_scene(s, grid, {}, map.get());
  EXPECT_EQ(scene.title, s.name + " - column-decided, thesis-grid, 3 robots x 4 targets, seed 42");
  EXPECT_TRUE(scene.blocked.empty());
  s.planner = "direct";
  EXPECT_EQ(make_path_scene(s, grid, {}, map.get()).title,
            s.name + " - column-decided, direct, 3 robots x 4 targets, seed 42");
}

TEST(PathsImage, TheObstaclesArenasBlockedCellsAreHatched) {
  Scenario s = default_scenario();
  s.arena = "obstacles";
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  const auto map = arena_occupancy(s.arena, default_models_dir());
  const render::PathScene scene = make_path_scene(s, grid, {}, map.get());
  ASSERT_EQ(scene.blocked.size(), 12u);
  EXPECT_EQ(scene.blocked[0].row, 0);
  EXPECT_EQ(scene.blocked[0].col, 4);
  EXPECT_NE(scene.title.find(", astar, "), std::string::npos) << scene.title;
  EXPECT_TRUE(make_path_scene(s, grid, {}).blocked.empty());  // no map given: none
}

}  // namespace
}  // namespace garcia::episode
