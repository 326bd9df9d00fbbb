// Scene validation, track prefixes at a time, and the palette.
#include "render/path_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace garcia::render {
namespace {

PathScene small_scene() {
  PathScene s;
  s.grid = {2, 3, 0.5, 0.0, 1.0};
  s.targets = {{1, 2, ""}};
  RobotTrack r;
  r.name = "a";
  r.samples = {{0.0, 0.25, 0.75, 0.0}, {1.0, 0.75, 0.75, 0.0}, {2.0, 0.75, 0.25, -1.5}};
  s.robots = {r};
  return s;
}

TEST(PathScene, GridCellCentresFollowRowsSouthColumnsEast) {
  const maps::GridSpec g{8, 10, 0.5, -2.5, 2.0};
  EXPECT_DOUBLE_EQ(g.cell_center_x(0), -2.25);
  EXPECT_DOUBLE_EQ(g.cell_center_y(0), 1.75);
  EXPECT_DOUBLE_EQ(g.cell_center_x(9), 2.25);
  EXPECT_DOUBLE_EQ(g.cell_center_y(7), -1.75);
  EXPECT_DOUBLE_EQ(g.width(), 5.0);
  EXPECT_DOUBLE_EQ(g.height(), 4.0);
}

TEST(PathScene, ValidationNamesTheBadField) {
  EXPECT_NO_THROW(validate_scene(small_scene()));
  auto expect_error = [](const PathScene& s, const std::string& needle) {
    try {
      validate_scene(s);
      ADD_FAILURE() << "accepted; expected an error naming " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  PathScene s = small_scene();
  s.grid.rows = 0;
  expect_error(s, "grid.rows");
  s = small_scene();
  s.grid.square = -1;
  expect_error(s, "grid.square");
  s = small_scene();
  s.grid.square = NAN;
  expect_error(s, "grid.square");
  s = small_scene();
  s.targets.push_back({2, 0, ""});
  expect_error(s, "targets[1]");
  s = small_scene();
  s.robots[0].samples[1].x = INFINITY;
  expect_error(s, "robots[0]");
  s = small_scene();
  s.robots[0].samples[2].t = 0.5;
  expect_error(s, "back in time");
}

TEST(PathScene, TrackUntilInterpolatesTheLastPose) {
  const RobotTrack r = small_scene().robots[0];
  EXPECT_TRUE(track_until(r, -0.1).empty());
  ASSERT_EQ(track_until(r, 0.0).size(), 1u);
  const auto half = track_until(r, 0.5);
  ASSERT_EQ(half.size(), 2u);
  EXPECT_DOUBLE_EQ(half[1].x, 0.5);
  EXPECT_DOUBLE_EQ(half[1].t, 0.5);
  const auto later = track_until(r, 1.5);
  ASSERT_EQ(later.size(), 3u);
  EXPECT_DOUBLE_EQ(later[2].y, 0.5);
  EXPECT_DOUBLE_EQ(later[2].yaw, -0.75);
  EXPECT_EQ(track_until(r, 99.0).size(), 3u);
  // Yaw goes the short way round across +-pi.
  RobotTrack w;
  w.samples = {{0.0, 0, 0, 3.0}, {1.0, 0, 0, -3.0}};
  const double mid = track_until(w, 0.5).back().yaw;
  EXPECT_NEAR(std::remainder(mid - std::numbers::pi, 2 * std::numbers::pi), 0.0, 1e-9);
}

TEST(PathScene, PaletteColoursAreDistinctAndNotGrey) {
  for (int i = 0; i < 40; ++i) {
    const Rgb8 a = palette_color(i);
    const int spread = std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]});
    EXPECT_GT(spread, 60) << "colour " << i << " is too grey to tell from the grid or text";
    for (int j = 0; j < i; ++j) {
      const Rgb8 b = palette_color(j);
      const int d = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
      EXPECT_GT(d, i < 10 ? 60 : 12) << "colours " << j << " and " << i << " are too close";
    }
  }
}

}  // namespace
}  // namespace garcia::render
