// Which cells of the map a robot may stand on and which moves between neighbouring cells it may
// make, as the robot's onboard map knows it. Physics-free: the episode computes it from the
// arena's compiled MuJoCo model (physics/occupancy_grid.h) and hands it to each agent with its
// configuration, as a lab would load a map file onto a real Garcia. Empty = everything free.
//
// Directions are the eight compass moves of maps/compass.h (N, NE, E, SE, S, SW, W, NW).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cell.h"
#include "maps/compass.h"

namespace garcia::maps {

struct OccupancyMap {
  int rows = 0;                     // map rows (0: no map, every cell and move free)
  int cols = 0;                     // map columns
  std::vector<std::uint8_t> cells;  // rows*cols, row-major: 1 = a robot cannot stand there
  std::vector<std::uint8_t> moves;  // rows*cols*8: 1 = the move from that cell in that
                                    // compass direction is blocked (or leaves the map)
  std::vector<std::string> why;     // rows*cols: what blocks the cell ("box_a"), "" if free

  bool empty() const { return rows == 0 || cols == 0; }  // no map: nothing is blocked
  bool inside(Cell c) const {
    return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols;
  }
  // The cell is on the map and blocked (false for any cell when the map is empty).
  bool blocked(Cell c) const {
    return !empty() && inside(c) && cells[static_cast<size_t>(c.row * cols + c.col)] != 0;
  }
  // The move from `c` in compass direction k is blocked (false when the map is empty).
  bool move_blocked(Cell c, int k) const {
    return !empty() && inside(c) &&
           moves[static_cast<size_t>((c.row * cols + c.col) * kCompassMoves + k)] != 0;
  }
  // What blocks the cell ("" when free or unknown).
  std::string reason(Cell c) const {
    return blocked(c) && !why.empty() ? why[static_cast<size_t>(c.row * cols + c.col)] : "";
  }
  int blocked_count() const {  // number of blocked cells
    int n = 0;
    for (auto b : cells) n += b != 0;
    return n;
  }
};

}  // namespace garcia::maps
