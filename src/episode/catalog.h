// The names a scenario may use: arenas (with their grids), allocators, planners. The episode
// layer fills it from the other layers' registries (builtin_catalog); tests may build their own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "maps/grid.h"

namespace garcia::episode {

struct ArenaInfo {
  std::string name;  // file stem (<models>/arenas/<name>.xml) or generated name (open-RxC)
  maps::GridSpec grid;     // the grid the arena declares
};

struct Catalog {
  std::vector<ArenaInfo> arenas;        // known arenas
  std::vector<std::string> allocators;  // allocator names of the registry
  std::vector<std::string> planners;    // planner names (thesis-grid, direct, ...)
  std::string models_dir;  // where the arenas were found; empty (a hand-built catalog): the
                           // arenas' obstacles are not checked (obstacle_check.h)

  // A listed arena, else a generated open-RxC one; nullopt if unknown. Throws
  // std::invalid_argument for an open-RxC name out of range.
  std::optional<ArenaInfo> find_arena(const std::string& name) const;
};

// The built-in catalog: registered allocators and planners, arenas found under `models_dir`.
Catalog builtin_catalog(const std::string& models_dir);
// The arena names under `models_dir`/arenas (file stems, sorted), without reading the files.
std::vector<std::string> arena_names(const std::string& models_dir);

}  // namespace garcia::episode
