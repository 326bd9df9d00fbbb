// Ray casting for the robots' IR rangers and edge detectors with a broad phase.
// MuJoCo 2.2.2's mj_ray (and its rangefinder sensor) tests every geom, so N robots x 8 rays
// cost O(N^2). kGrid keeps a uniform grid over the arena: static geoms are binned once by
// their bounding box, moving geoms (robots, loose objects) by their bounding sphere at each
// update(); a ray tests only the geoms binned in the cells its segment's box overlaps, with
// mju_rayGeom. kMujoco calls mj_ray (the O(N^2) baseline, for benchmarks and cross-checks);
// its bodyexclude drops only a robot's root body, so that robot's wheels stay in its rays' way.
// Ray-visible geoms: groups 0 and 1 (group 2 = floor decoration, 3+ = collision only).
// Not thread-safe: the World thread owns it.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

#include "physics/scene_builder.h"

namespace garcia {

enum class RayMode { kGrid, kMujoco };  // broad phase, or MuJoCo's test-every-geom mj_ray

class RayCaster {
 public:
  // `robots` gives each robot's geom range (a ray from robot i ignores robot i's geoms); `d`
  // holds the initial state (its kinematics are recomputed here to bin the static geoms).
  RayCaster(const mjModel* m, mjData* d, const std::vector<RobotIds>& robots, RayMode mode,
            double cell_size = 0.5);
  void update(const mjData* d);  // re-bin moving geoms at their current poses (kGrid)
  // Distance from `pnt` along unit `dir` to the nearest ray-visible geom not of robot
  // `exclude_robot` (-1: none), if within `max_dist`; otherwise -1.
  double cast(const mjData* d, const mjtNum pnt[3], const mjtNum dir[3], double max_dist,
              int exclude_robot);
  RayMode mode() const { return mode_; }               // as constructed
  std::uint64_t casts() const { return casts_; }       // rays cast so far
  std::uint64_t geom_tests() const { return tests_; }  // narrow-phase tests so far

 private:
  int cell_index(int ix, int iy) const { return iy * nx_ + ix; }  // flat cell index
  int clamp_x(double x) const;                                    // cell column of x, clamped
  int clamp_y(double y) const;                                    // cell row of y, clamped
  double test_geom(const mjData* d, int g, const mjtNum pnt[3], const mjtNum dir[3]) const;

  const mjModel* m_;                       // the model (not owned)
  RayMode mode_;                           // grid or mj_ray
  std::vector<int> geom_robot_;            // geom -> robot index, or -1
  std::vector<int> robot_body_;            // robot index -> root body (for mj_ray's exclude)
  std::vector<int> always_;                // ray-visible planes (infinite): always tested
  std::vector<int> moving_;                // ray-visible geoms of non-static bodies
  double cell_ = 0.5, x0_ = 0, y0_ = 0;    // cell size and grid corner (min x, min y)
  int nx_ = 1, ny_ = 1;                    // grid size in cells
  std::vector<std::vector<int>> static_;   // per cell: static geoms
  std::vector<std::vector<int>> dynamic_;  // per cell: moving geoms (rebuilt by update())
  std::vector<std::uint32_t> stamp_;       // per geom: last query that tested it
  std::uint32_t query_ = 0;                // current query number
  std::uint64_t casts_ = 0, tests_ = 0;    // statistics
};

}  // namespace garcia
