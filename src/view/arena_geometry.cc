#include "view/arena_geometry.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "episode/arena_occupancy.h"
#include "episode/scene_spec.h"
#include "physics/scene_builder.h"

namespace garcia::view {

namespace {

// A geom is static when no body between it and the world has a joint or is a mocap body.
bool is_static(const mjModel* m, int geom) {
  for (int b = m->geom_bodyid[geom]; b > 0; b = m->body_parentid[b]) {
    if (m->body_jntnum[b] > 0 || m->body_mocapid[b] >= 0) return false;
  }
  return true;
}

// Walls and obstacles: static, colliding, not decoration (group 2) and not ground (the floors
// and table tops the wheels touch have conaffinity bit 2, models/arenas/*.xml).
bool is_obstacle(const mjModel* m, int g) {
  if (m->geom_type[g] == mjGEOM_PLANE || m->geom_group[g] == 2) return false;
  if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) return false;
  if ((m->geom_conaffinity[g] & 2) != 0) return false;
  return is_static(m, g);
}

}  // namespace

ArenaGeometry arena_geometry(const episode::Scenario& s, const std::string& models_dir) {
  const std::string dir = models_dir.empty() ? default_models_dir() : models_dir;
  Scene scene = build_scene(episode::scene_spec_of(s, dir));
  const mjModel* m = scene.model.get();
  MjDataPtr data(mj_makeData(m));
  mj_forward(m, data.get());
  ArenaGeometry out;
  out.grid = scene.grid;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!is_obstacle(m, g)) continue;
    FloorShape f;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    f.name = name != nullptr ? name : "";
    const mjtNum* p = data->geom_xpos + 3 * g;
    const mjtNum* R = data->geom_xmat + 9 * g;  // row-major 3x3: column 0 is the local x axis
    f.x = p[0];
    f.y = p[1];
    f.z = p[2];
    const mjtNum* size = m->geom_size + 3 * g;
    if (m->geom_type[g] == mjGEOM_BOX) {
      f.shape = "box";
      f.yaw = std::atan2(R[3], R[0]);
      f.hx = size[0];
      f.hy = size[1];
      f.hz = size[2];
    } else {  // cylinders, capsules, spheres, ellipsoids, meshes: a circle of their radius
      f.shape = "circle";
      f.r = m->geom_type[g] == mjGEOM_MESH ? m->geom_rbound[g] : size[0];
      f.hz = m->geom_type[g] == mjGEOM_CYLINDER || m->geom_type[g] == mjGEOM_CAPSULE ? size[1]
                                                                                     : size[0];
    }
    const int mat = m->geom_matid[g];
    const float* rgba = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
    for (int k = 0; k < 4; ++k) f.rgba[k] = rgba[k];
    out.shapes.push_back(std::move(f));
  }
  const auto map = episode::arena_occupancy(s.arena, dir);
  if (map && !map->empty()) {
    for (int r = 0; r < map->rows; ++r) {
      for (int c = 0; c < map->cols; ++c) {
        if (map->blocked(Cell{r, c})) out.blocked.push_back(Cell{r, c});
      }
    }
  }
  return out;
}

}  // namespace garcia::view
