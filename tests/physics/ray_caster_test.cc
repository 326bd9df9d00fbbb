#include "physics/ray_caster.h"

#include <cmath>

#include "core/rng.h"
#include "physics/demo_drive.h"
#include "physics_test_support.h"

namespace garcia {
namespace {

class RayCasterTest : public testing::PhysicsTest {};

// The broad phase must give exactly what MuJoCo's test-every-geom mj_ray gives.
TEST_F(RayCasterTest, GridAgreesWithMjRayOnRandomRays) {
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = spread_placements(build_scene(spec).grid, 12);
  Scene scene = build_scene(spec);
  const mjModel* m = scene.model.get();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  RayCaster grid(m, d, scene.robots, RayMode::kGrid), ref(m, d, scene.robots, RayMode::kMujoco);
  grid.update(d);
  Rng rng(42);
  int hits = 0;
  for (int k = 0; k < 5000; ++k) {
    const mjtNum p[3] = {rng.uniform(-2.2, 2.2), rng.uniform(-2.2, 2.2), rng.uniform(0.005, 0.3)};
    const double yaw = rng.uniform(-3.2, 3.2), pitch = rng.uniform(-1.6, 0.3);
    const mjtNum dir[3] = {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                           std::sin(pitch)};
    // mj_ray's bodyexclude leaves a robot's wheel bodies in, so compare without exclusion here.
    const int exclude = -1;
    const double a = grid.cast(d, p, dir, 0.5, exclude), b = ref.cast(d, p, dir, 0.5, exclude);
    int gid = -1;
    const mjtByte groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};
    mj_ray(m, d, p, dir, groups, 1, -1, &gid);
    ASSERT_NEAR(a, b, 1e-9) << "ray " << k << " mj_ray hit geom " << gid << " ("
                            << (gid >= 0 ? mj_id2name(m, mjOBJ_GEOM, gid) : "none") << ") from "
                            << p[0] << " " << p[1] << " " << p[2];
    hits += a >= 0;
  }
  EXPECT_GT(hits, 1000);                               // the test exercises hits
  EXPECT_LT(grid.geom_tests(), ref.geom_tests() / 5);  // and the grid saves work
  mj_deleteData(d);
}

}  // namespace
}  // namespace garcia
