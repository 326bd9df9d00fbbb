// Shared fixtures for the render tests: an inline MJCF arena (a 10 x 8 grid of 0.5 m cells,
// floor, three box robots with free joints, one emissive blue marker tile) and a path scene
// on it whose L-shaped paths do not cross.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "render/path_scene.h"

namespace garcia::render::testing {

// Loads the test arena; fails the test (ADD_FAILURE) and returns nullptr on a compile error.
mjModel* load_test_model();

// Records MuJoCo warnings from its construction on; tests assert none arrived.
class WarningTrap {
 public:
  WarningTrap();
  ~WarningTrap();
  static std::vector<std::string>& warnings();  // messages recorded so far
};

// A test with the test arena's model and data (forwarded once); with `fail_on_warnings`, a
// MuJoCo warning raised during the test fails it.
class TestModelTest : public ::testing::Test {
 protected:
  explicit TestModelTest(bool fail_on_warnings = true) : fail_on_warnings_(fail_on_warnings) {}
  void SetUp() override {
    model_ = load_test_model();
    ASSERT_NE(model_, nullptr);
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
  }
  void TearDown() override {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
    if (fail_on_warnings_) {
      EXPECT_TRUE(WarningTrap::warnings().empty())
          << "MuJoCo warning: " << WarningTrap::warnings().front();
    }
  }

  WarningTrap trap_;             // records warnings from the test's start
  mjModel* model_ = nullptr;     // the test arena
  mjData* data_ = nullptr;       // its state
  const bool fail_on_warnings_;  // TearDown checks the trap
};

inline constexpr double kMarkerX = 1.85;    // centre of the blue tile, metres
inline constexpr double kMarkerY = -0.35;   // centre of the blue tile, metres
inline constexpr double kMarkerHalf = 0.1;  // half side of the blue tile, metres

maps::GridSpec test_grid();  // 8 rows x 10 cols, 0.5 m, NW corner (-2.5, 2.0)

// Poses every 0.1 s along the cell-centre waypoints at 0.2 m/s, pivoting in place at 1 rad/s
// at each corner, facing along each leg.
std::vector<PoseSample> drive(const maps::GridSpec& g,
                              const std::vector<std::pair<int, int>>& cells, double t0 = 0.0);

// Three robots (bodies r0, r1, r2 unless bodies == false), four targets, a title.
PathScene test_scene(bool bodies = true);

// The waypoints (row, col) of robot i in test_scene().
std::vector<std::pair<int, int>> test_route(int i);

// A crowd on an open rows x cols grid of 0.3 m cells (no model bodies): n robots and n targets
// at distinct cells drawn from `seed`, robot i driving an L (along its row, then its column)
// to target i, which it serves on arrival (judged targets, as a mission's). Robot names
// "r<i> 127.0.0.<10+i>", target labels "t<i>", as an episode names them.
PathScene crowd_scene(int n, int rows, int cols, unsigned seed);

}  // namespace garcia::render::testing
