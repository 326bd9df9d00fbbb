// Shared helpers for the physics tests: a fixture that fails the test on any MuJoCo warning,
// and small builders for worlds with robots at given poses.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "physics/world.h"

namespace garcia::testing {

// Records every MuJoCo warning (mju_user_warning) raised while a test runs.
inline std::vector<std::string>& mujoco_warnings() {
  static std::vector<std::string> w;
  return w;
}
inline std::mutex& mujoco_warnings_mutex() {
  static std::mutex mu;
  return mu;
}

class PhysicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::lock_guard<std::mutex> lock(mujoco_warnings_mutex());
    mujoco_warnings().clear();
    mju_user_warning = [](const char* msg) {
      std::lock_guard<std::mutex> l(mujoco_warnings_mutex());
      mujoco_warnings().push_back(msg);
    };
  }
  void TearDown() override {
    std::lock_guard<std::mutex> lock(mujoco_warnings_mutex());
    for (const auto& w : mujoco_warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
    mju_user_warning = nullptr;
  }
};

// A robot at an exact pose.
inline RobotPlacement at(double x, double y, double yaw) {
  RobotPlacement p;
  p.pose = Pose2{x, y, yaw};
  return p;
}

// A world on `arena` with the given robots.
inline std::unique_ptr<World> make_world(const std::string& arena,
                                         std::vector<RobotPlacement> robots,
                                         WorldConfig config = {}, LockstepGate* gate = nullptr) {
  SceneSpec spec;
  spec.arena = arena;
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = std::move(robots);
  return std::make_unique<World>(build_scene(spec), config, gate);
}

// Runs until robot i's queue is idle (or max_s), then a little longer for it to settle.
inline void run_until_idle(World& w, int i, double max_s = 60) {
  w.run_until([&] { return w.body(i).idle(); }, max_s);
  w.run_for(0.2);
}

inline double angle_diff(double a, double b) {
  return std::remainder(a - b, 2 * std::numbers::pi);
}
inline double deg(double rad) {
  return rad * 180 / std::numbers::pi;
}

}  // namespace garcia::testing
