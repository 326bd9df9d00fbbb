// Which static obstacles a robot's chassis would overlap (or come near) standing at a pose:
// tested with MuJoCo's own collision functions on a scratch copy of the scene's state, before
// anything runs. An obstacle is a geom welded to the world that the chassis can collide with
// (walls, boxes, pillars); ground geoms (conaffinity bit 2: floors, table tops) are not
// obstacles, but the probe can say whether one lies under a point.
#pragma once

#include <string>
#include <vector>

#include "physics/mujoco_ptr.h"
#include "physics/robot_hardware.h"
#include "physics/scene_builder.h"

namespace garcia {

// An axis-aligned box in the world's x-y plane, metres.
struct Box2 {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // corners
  bool intersects(const Box2& o) const {              // do the two boxes share a point?
    return min_x <= o.max_x && o.min_x <= max_x && min_y <= o.max_y && o.min_y <= max_y;
  }
};

class ObstacleProbe {
 public:
  // Probes with robot `robot` of `scene` (which must outlive the probe). Throws
  // std::invalid_argument when the scene has no such robot.
  ObstacleProbe(const Scene& scene, int robot);
  // Obstacle geoms the chassis overlaps (penetrates) with the body origin at `pose`, in id order.
  std::vector<int> overlapping(const Pose2& pose);
  // Obstacle geoms closer than `margin_m` to the chassis at `pose` (0: overlapping), in id order.
  std::vector<int> within(const Pose2& pose, double margin_m);
  // The geom's name, or "geom #k of body B" (B the body's name or number) when it has none.
  std::string label(int geom) const;
  // Largest distance from the body origin to any point of the chassis, metres (x-y plane).
  double chassis_reach_m() const { return reach_; }
  // Bounding boxes (x-y) of the obstacles, conservative; an unbounded geom (a plane) is huge.
  const std::vector<Box2>& obstacle_bounds() const { return bounds_; }
  // Is there a ground geom within `below_m` under the world point (x, y, z)?
  bool ground_below(double x, double y, double z, double below_m) const;

 private:
  const mjModel* m_;            // the scene's model (not owned)
  MjDataPtr d_;                 // scratch state: only robot_'s free joint is moved
  RobotIds robot_;              // the probing robot's ids
  std::vector<int> obstacles_;  // static, collidable, non-ground geoms
  std::vector<Box2> bounds_;    // obstacles_[k]'s x-y bounding box
  std::vector<int> grounds_;    // static ground geoms (floors, table tops)
  double reach_ = 0;            // chassis_reach_m()
};

}  // namespace garcia
