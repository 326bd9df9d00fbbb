#include "physics/static_sight.h"

#include <algorithm>

namespace garcia {

StaticSight::StaticSight(const mjModel* m, const mjData* d, double z) : z_(z) {
  for (int g = 0; g < m->ngeom; ++g) {
    const bool welded = m->body_weldid[m->geom_bodyid[g]] == 0;  // part of the world
    const bool ground = (m->geom_conaffinity[g] & 2) != 0;       // floors, table tops
    const bool solid = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    const int type = m->geom_type[g];
    if (!welded || ground || !solid || type == mjGEOM_PLANE || type == mjGEOM_HFIELD) continue;
    Geom o;
    o.type = type;
    std::copy_n(m->geom_size + 3 * g, 3, o.size.begin());
    std::copy_n(d->geom_xpos + 3 * g, 3, o.pos.begin());
    std::copy_n(d->geom_xmat + 9 * g, 9, o.mat.begin());
    const double r = m->geom_rbound[g];
    o.min_x = o.pos[0] - r;
    o.max_x = o.pos[0] + r;
    o.min_y = o.pos[1] - r;
    o.max_y = o.pos[1] + r;
    geoms_.push_back(o);
  }
}

bool StaticSight::blocked(double x0, double y0, double x1, double y1) const {
  const mjtNum pnt[3] = {x0, y0, z_};
  const mjtNum vec[3] = {x1 - x0, y1 - y0, 0};  // the ray's x runs 0..1 along the segment
  const double lo_x = std::min(x0, x1), hi_x = std::max(x0, x1);
  const double lo_y = std::min(y0, y1), hi_y = std::max(y0, y1);
  for (const Geom& o : geoms_) {
    if (o.max_x < lo_x || o.min_x > hi_x || o.max_y < lo_y || o.min_y > hi_y) continue;
    const mjtNum x = mju_rayGeom(o.pos.data(), o.mat.data(), o.size.data(), pnt, vec, o.type);
    if (x >= 0 && x <= 1) return true;
  }
  return false;
}

}  // namespace garcia
