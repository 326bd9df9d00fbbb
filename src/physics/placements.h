// Robots spread over a grid: the placement of the tiled World's robots (tile_set.cc) and of
// the headless demos and benchmarks (cli/demo_drive.h, cli/physics_bench.h).
#pragma once

#include <vector>

#include "maps/grid.h"
#include "physics/scene_builder.h"

namespace garcia {

// N placements on distinct cells spread evenly over the grid, facing North, leaving the
// cell to the North and East of each free where the grid allows (room for a square).
// Throws std::invalid_argument if the grid has fewer than n cells.
std::vector<RobotPlacement> spread_placements(const maps::GridSpec& grid, int n);

}  // namespace garcia
