#include "episode/scene_spec.h"

namespace garcia::episode {

SceneSpec scene_spec_of(const Scenario& s, const std::string& models_dir) {
  SceneSpec spec;
  spec.arena = s.arena;
  spec.models_dir = models_dir;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    RobotPlacement p;
    p.name = "r" + std::to_string(i);
    p.cell = s.robots[i].cell;
    maps::yaw_of_direction(s.robots[i].facing, &p.yaw);
    spec.robots.push_back(p);
  }
  return spec;
}

}  // namespace garcia::episode
