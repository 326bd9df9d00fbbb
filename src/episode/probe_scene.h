// The arena compiled with one robot, "probe", at cell (0, 0): the scene the occupancy map
// (arena_occupancy.h) and the obstacle checks (obstacle_check.h) both probe, compiled once per
// process, models directory and arena.
#pragma once

#include <memory>
#include <string>

#include "physics/scene_builder.h"

namespace garcia::episode {

// The probe scene of `arena` (a name, a file or open-RxC) under `models_dir` ("" = the default
// directory); thread-safe, compiled on first use and kept. Throws what build_scene throws for
// an unknown or broken arena (and compiles it again on the next call).
std::shared_ptr<const Scene> probe_scene(const std::string& arena, const std::string& models_dir);

}  // namespace garcia::episode
