// The names a scenario may use: arenas (with their grids), allocators, planners. The episode
// layer fills it from the other layers' registries (builtin_catalog); tests may build their own.
#pragma once

#include <string>
#include <vector>

#include "physics/grid.h"

namespace garcia::episode {

struct ArenaInfo {
  std::string name;  // file stem: <models>/arenas/<name>.xml
  GridSpec grid;     // the grid the arena declares
};

struct Catalog {
  std::vector<ArenaInfo> arenas;        // known arenas
  std::vector<std::string> allocators;  // allocator names of the registry
  std::vector<std::string> planners;    // planner names (thesis-grid, direct, ...)
  std::string models_dir;  // where the arenas were found; empty (a hand-built catalog): the
                           // arenas' obstacles are not checked (obstacle_check.h)

  const ArenaInfo* find_arena(const std::string& name) const;  // nullptr if unknown
};

// The built-in catalog: registered allocators and planners, arenas found under `models_dir`.
Catalog builtin_catalog(const std::string& models_dir);

}  // namespace garcia::episode
