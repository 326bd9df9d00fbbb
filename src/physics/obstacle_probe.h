// Which static obstacles a robot's chassis would overlap standing at a pose: tested with
// MuJoCo's own collision functions on a scratch copy of the scene's state, before anything runs.
// An obstacle is a geom welded to the world that the chassis can collide with (walls, boxes,
// pillars); ground geoms (conaffinity bit 2: floors, table tops) are not obstacles.
#pragma once

#include <string>
#include <vector>

#include "physics/mujoco_ptr.h"
#include "physics/robot_hardware.h"
#include "physics/scene_builder.h"

namespace garcia {

class ObstacleProbe {
 public:
  // Probes with robot `robot` of `scene` (which must outlive the probe). Throws
  // std::invalid_argument when the scene has no such robot.
  ObstacleProbe(const Scene& scene, int robot);
  // Obstacle geoms the chassis overlaps (penetrates) with the body origin at `pose`, in id order.
  std::vector<int> overlapping(const Pose2& pose);
  // The geom's name, or "geom #k of body B" (B the body's name or number) when it has none.
  std::string label(int geom) const;

 private:
  const mjModel* m_;            // the scene's model (not owned)
  MjDataPtr d_;                 // scratch state: only robot_'s free joint is moved
  RobotIds robot_;              // the probing robot's ids
  std::vector<int> obstacles_;  // static, collidable, non-ground geoms
};

}  // namespace garcia
