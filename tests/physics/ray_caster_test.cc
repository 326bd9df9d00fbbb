#include "physics/ray_caster.h"

#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "physics/placements.h"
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

// Own-geom exclusion against raw mj_ray. mj_ray's bodyexclude drops one body only (a robot's
// wheels are child bodies), so the reference is mj_ray on a copy of the model in which every
// geom of the excluded robot's body tree (found by body_rootid, not by the caster's geom range)
// is moved to a group the ray does not see. Rays start around and inside each robot, where its
// own chassis and wheels are in the way.
TEST_F(RayCasterTest, OwnGeomExclusionMatchesMjRayWithoutThatRobot) {
  SceneSpec spec;
  spec.arena = "obstacles";
  spec.models_dir = GARCIA_MODELS_DIR;
  spec.robots = spread_placements(build_scene(spec).grid, 6);
  Scene scene = build_scene(spec);
  const mjModel* m = scene.model.get();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  RayCaster grid(m, d, scene.robots, RayMode::kGrid);
  grid.update(d);
  const mjtByte groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};
  Rng rng(7);
  int own_hits = 0, compared = 0, hits = 0;
  for (int r = 0; r < static_cast<int>(scene.robots.size()); ++r) {
    mjModel* without = mj_copyModel(nullptr, m);
    const int root = scene.robots[static_cast<std::size_t>(r)].body;
    int own = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->body_rootid[m->geom_bodyid[g]] == root) without->geom_group[g] = 5, ++own;
    ASSERT_GE(own, 3) << "robot " << r << ": chassis and two wheels expected";
    const mjtNum* c = d->xpos + 3 * root;
    for (int k = 0; k < 400; ++k) {
      const mjtNum p[3] = {c[0] + rng.uniform(-0.15, 0.15), c[1] + rng.uniform(-0.15, 0.15),
                           rng.uniform(0.005, 0.12)};
      const double yaw = rng.uniform(-3.2, 3.2), pitch = rng.uniform(-0.6, 0.3);
      const mjtNum dir[3] = {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                             std::sin(pitch)};
      int g_all = -1, g_ref = -1;
      const double all = mj_ray(m, d, p, dir, groups, 1, -1, &g_all);
      const double ref_raw = mj_ray(without, d, p, dir, groups, 1, -1, &g_ref);
      const double ref = (ref_raw >= 0 && ref_raw <= 1.0) ? ref_raw : -1;
      const double got = grid.cast(d, p, dir, 1.0, r);
      if (all >= 0 && all <= 1.0 && g_all >= 0 && m->body_rootid[m->geom_bodyid[g_all]] == root)
        ++own_hits;  // without the exclusion this ray would have hit robot r itself
      ASSERT_NEAR(got, ref, 1e-9)
          << "robot " << r << " ray " << k << ": reference hit "
          << (g_ref >= 0 ? mj_id2name(m, mjOBJ_GEOM, g_ref) : "none") << " from " << p[0] << " "
          << p[1] << " " << p[2];
      ++compared;
      hits += got >= 0;
    }
    mj_deleteModel(without);
  }
  std::printf("%d rays, %d hits, %d would have hit their own robot\n", compared, hits, own_hits);
  EXPECT_GT(own_hits, 200);  // the exclusion mattered on many rays
  EXPECT_GT(hits, 300);      // and the others still hit the floor, walls and other robots
  mj_deleteData(d);
}

}  // namespace
}  // namespace garcia
