// Occupancy maps for the planner tests: a rows x cols map with some cells blocked (named),
// every move leaving the map marked blocked, as the episode's occupancy grid marks them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "maps/occupancy.h"

namespace garcia::plan::testing {

// `blocked`: cells and the name of what blocks each.
inline maps::OccupancyMap make_map(int rows, int cols,
                             const std::vector<std::pair<Cell, std::string>>& blocked = {}) {
  maps::OccupancyMap m;
  m.rows = rows;
  m.cols = cols;
  m.cells.assign(static_cast<size_t>(rows * cols), 0);
  m.why.assign(static_cast<size_t>(rows * cols), "");
  m.moves.assign(static_cast<size_t>(rows * cols * maps::kCompassMoves), 0);
  for (const auto& [c, name] : blocked) {
    m.cells[static_cast<size_t>(c.row * cols + c.col)] = 1;
    m.why[static_cast<size_t>(c.row * cols + c.col)] = name;
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      for (int k = 0; k < maps::kCompassMoves; ++k) {
        const Cell to{r + maps::kMoveDRow[static_cast<size_t>(k)],
                           c + maps::kMoveDCol[static_cast<size_t>(k)]};
        if (!m.inside(to)) m.moves[static_cast<size_t>((r * cols + c) * maps::kCompassMoves + k)] = 1;
      }
    }
  }
  return m;
}

}  // namespace garcia::plan::testing
