// Sight lines against the arena's static geometry, for the radio's walls (net/radio.h): is
// there a wall or obstacle geom between two points at one height? The static obstacle geoms
// (welded to the world, collidable, not ground: walls, boxes, pillars) are copied once from the
// model at its initial pose, so a query reads no mjData and any thread may call it while the
// World steps. Robots, loose objects, floors and decoration never block.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace garcia {

class StaticSight {
 public:
  // Copies the static obstacles of `m` posed in `d` (after kinematics). The sight lines run
  // at height `z` (world frame, metres).
  StaticSight(const mjModel* m, const mjData* d, double z);
  // Does a static obstacle cross the segment (x0, y0) -> (x1, y1) at height z?
  bool blocked(double x0, double y0, double x1, double y1) const;
  int obstacles() const { return static_cast<int>(geoms_.size()); }  // geoms it tests

 private:
  struct Geom {
    int type = 0;                   // mjtGeom
    std::array<mjtNum, 3> size{};   // geom_size
    std::array<mjtNum, 3> pos{};    // world position
    std::array<mjtNum, 9> mat{};    // world orientation, row-major
    double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // x-y bounds (bounding sphere)
  };
  std::vector<Geom> geoms_;  // the static obstacles
  double z_ = 0;             // height of the sight lines
};

}  // namespace garcia
