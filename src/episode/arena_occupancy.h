// The occupancy map of an arena by name (physics/occupancy_grid.h), computed on its probe scene
// (probe_scene.h) once per process and arena: every robot of an episode shares the one const map.
#pragma once

#include <memory>
#include <string>

#include "maps/occupancy.h"

namespace garcia::episode {

// The map of `arena` (a name, a file or open-RxC) under `models_dir`; thread-safe. Throws what
// build_scene throws for an unknown or broken arena.
std::shared_ptr<const maps::OccupancyMap> arena_occupancy(const std::string& arena,
                                                            const std::string& models_dir);

}  // namespace garcia::episode
