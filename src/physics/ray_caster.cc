#include "physics/ray_caster.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace garcia {
namespace {

// Metres beyond the grid's margin past which a moving geom is not binned.
constexpr double kParkedOff = 4.0;

bool ray_visible(const mjModel* m, int g) {
  return m->geom_group[g] == 0 || m->geom_group[g] == 1;
}

// World-axis half extents of geom g's bounding box (box: exact; others: bounding sphere).
void half_extents(const mjModel* m, const mjData* d, int g, double out[2]) {
  if (m->geom_type[g] == mjGEOM_BOX) {
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* s = m->geom_size + 3 * g;
    for (int i = 0; i < 2; ++i) {
      out[i] =
          std::abs(R[3 * i]) * s[0] + std::abs(R[3 * i + 1]) * s[1] + std::abs(R[3 * i + 2]) * s[2];
    }
  } else {
    out[0] = out[1] = m->geom_rbound[g];
  }
}

}  // namespace

RayCaster::RayCaster(const mjModel* m, mjData* d, const std::vector<RobotIds>& robots, RayMode mode,
                     double cell_size)
    : m_(m), mode_(mode), geom_robot_(m->ngeom, -1), stamp_(m->ngeom, 0) {
  assert(cell_size > 0);
  cell_ = cell_size;
  for (size_t i = 0; i < robots.size(); ++i) {
    robot_body_.push_back(robots[i].body);
    for (int g = robots[i].geom_begin; g < robots[i].geom_end; ++g) {
      geom_robot_[g] = static_cast<int>(i);
    }
  }
  // Static geoms' boxes need their world poses.
  mj_kinematics(m, d);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  std::vector<int> statics;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!ray_visible(m, g)) continue;
    const int body = m->geom_bodyid[g];  // mocap bodies (tile ghosts) move though welded
    const bool is_static = m->body_weldid[body] == 0 && m->body_mocapid[body] < 0;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_rbound[g] <= 0) {
      always_.push_back(g);
    } else if (!is_static) {
      moving_.push_back(g);
    } else {
      statics.push_back(g);
    }
    if (m->geom_type[g] == mjGEOM_PLANE) continue;
    double h[2];
    half_extents(m, d, g, h);
    for (int i = 0; i < 2; ++i) {
      lo[i] = std::min(lo[i], d->geom_xpos[3 * g + i] - h[i]);
      hi[i] = std::max(hi[i], d->geom_xpos[3 * g + i] + h[i]);
    }
  }
  if (lo[0] > hi[0]) lo[0] = lo[1] = hi[0] = hi[1] = 0;
  x0_ = lo[0] - cell_;
  y0_ = lo[1] - cell_;
  nx_ = std::clamp(static_cast<int>(std::ceil((hi[0] - x0_) / cell_)) + 1, 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil((hi[1] - y0_) / cell_)) + 1, 1, 4096);
  static_.resize(static_cast<size_t>(nx_) * ny_);
  dynamic_.resize(static_.size());
  for (int g : statics) {
    double h[2];
    half_extents(m, d, g, h);
    const double* p = d->geom_xpos + 3 * g;
    for (int iy = clamp_y(p[1] - h[1]); iy <= clamp_y(p[1] + h[1]); ++iy) {
      for (int ix = clamp_x(p[0] - h[0]); ix <= clamp_x(p[0] + h[0]); ++ix) {
        static_[cell_index(ix, iy)].push_back(g);
      }
    }
  }
}

int RayCaster::clamp_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, nx_ - 1);
}
int RayCaster::clamp_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, ny_ - 1);
}

void RayCaster::update(const mjData* d) {
  if (mode_ != RayMode::kGrid) return;
  for (auto& c : dynamic_) c.clear();
  const double x1 = x0_ + nx_ * cell_ + kParkedOff, y1 = y0_ + ny_ * cell_ + kParkedOff;
  for (int g : moving_) {
    const double* p = d->geom_xpos + 3 * g;
    const double r = m_->geom_rbound[g];
    // Far off the arena (a tile's parked slots): no ray from a robot on it can reach.
    if (p[0] + r < x0_ - kParkedOff || p[0] - r > x1 || p[1] + r < y0_ - kParkedOff ||
        p[1] - r > y1) {
      continue;
    }
    for (int iy = clamp_y(p[1] - r); iy <= clamp_y(p[1] + r); ++iy) {
      for (int ix = clamp_x(p[0] - r); ix <= clamp_x(p[0] + r); ++ix) {
        dynamic_[cell_index(ix, iy)].push_back(g);
      }
    }
  }
}

double RayCaster::test_geom(const mjData* d, int g, const mjtNum pnt[3],
                            const mjtNum dir[3]) const {
  switch (m_->geom_type[g]) {
    case mjGEOM_MESH:
      return mj_rayMesh(m_, d, g, pnt, dir);
    case mjGEOM_HFIELD:
      return mj_rayHfield(m_, d, g, pnt, dir);
    default:
      return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m_->geom_size + 3 * g, pnt,
                         dir, m_->geom_type[g]);
  }
}

double RayCaster::cast(const mjData* d, const mjtNum pnt[3], const mjtNum dir[3], double max_dist,
                       int exclude_robot) {
  ++casts_;
  if (mode_ == RayMode::kMujoco) {
    const mjtByte groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};
    const int exclude = exclude_robot >= 0 ? robot_body_[exclude_robot] : -1;
    int geom = -1;
    tests_ += static_cast<std::uint64_t>(m_->ngeom);
    const double x = mj_ray(m_, d, pnt, dir, groups, 1, exclude, &geom);
    return (x >= 0 && x <= max_dist) ? x : -1;
  }
  if (++query_ == 0) {  // wrapped: reset the stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
  double best = -1;
  auto consider = [&](int g) {
    if (stamp_[g] == query_ || (exclude_robot >= 0 && geom_robot_[g] == exclude_robot)) return;
    stamp_[g] = query_;
    ++tests_;
    const double x = test_geom(d, g, pnt, dir);
    if (x >= 0 && x <= max_dist && (best < 0 || x < best)) best = x;
  };
  for (int g : always_) consider(g);
  const double ex = pnt[0] + dir[0] * max_dist, ey = pnt[1] + dir[1] * max_dist;
  const int ix0 = clamp_x(std::min(pnt[0], ex)), ix1 = clamp_x(std::max(pnt[0], ex));
  const int iy0 = clamp_y(std::min(pnt[1], ey)), iy1 = clamp_y(std::max(pnt[1], ey));
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      for (int g : static_[cell_index(ix, iy)]) consider(g);
      for (int g : dynamic_[cell_index(ix, iy)]) consider(g);
    }
  }
  return best;
}

}  // namespace garcia
