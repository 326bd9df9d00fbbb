// Tests of src/episode/arena_occupancy.*: one map per arena and process, shared; the map is the
// arena's (physics/occupancy_grid.h is tested in tests/physics); unknown arenas are refused.
#include "episode/arena_occupancy.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

class ArenaOccupancyTest : public testing::NoMujocoWarnings {};

TEST_F(ArenaOccupancyTest, OneSharedMapPerArena) {
  const std::string models = default_models_dir();
  const auto a = arena_occupancy("obstacles", models);
  const auto b = arena_occupancy("obstacles", models);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->rows, 8);
  EXPECT_EQ(a->cols, 8);
  EXPECT_EQ(a->blocked_count(), 12);
  EXPECT_EQ(a->reason({2, 2}), "box_a");
  const auto t = arena_occupancy("thesis-10x8", models);
  EXPECT_NE(t.get(), a.get());
  EXPECT_EQ(t->rows, 10);
  EXPECT_EQ(t->cols, 8);
  EXPECT_EQ(t->blocked_count(), 0);
}

TEST_F(ArenaOccupancyTest, ALargeOpenFieldIsQuick) {
  // Only cells near a wall are probed: 100 x 100 cells take well under a second.
  const auto start = std::chrono::steady_clock::now();
  const auto m = arena_occupancy("open-100x100", default_models_dir());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(m->rows, 100);
  EXPECT_EQ(m->blocked_count(), 0);
  EXPECT_LT(s, 5.0);
}

TEST_F(ArenaOccupancyTest, AnUnknownArenaIsRefused) {
  EXPECT_THROW(arena_occupancy("no-such-arena", default_models_dir()), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::episode
