// What the map-aware planners (astar, prioritized) share: headings in eighths of a turn, the
// motion vocabulary's costs, and which one-cell moves the map allows (docs/motion.md).
#pragma once

#include <string>
#include <vector>

#include "maps/occupancy.h"
#include "core/cell.h"
#include "maps/compass.h"
#include "maps/grid.h"

namespace garcia::plan {

inline constexpr int kHeadings = 8;  // 0 = N, 1 = NE, ... 7 = NW (maps::Dir order, clockwise)

double heading_yaw(int h);           // world yaw of heading h, in (-pi, pi] (N = +pi/2, E = 0)
int heading_of(maps::Dir dir);        // heading of a facing; kUnknown = North (0)
double pivot_between(int a, int b);  // radians from heading a to b, counter-clockwise +, (-pi, pi]
double step_metres(int k, double square);  // one move in direction k: square, diagonals sqrt(2)x
// Lower bound of the metres between two cells with 8 compass moves (octile distance).
double octile_metres(Cell a, Cell b, double square);
std::string cell_label(Cell c);  // "(row, col)"

// The cells a robot may enter and the one-cell moves it may make: on the grid, not blocked on
// the occupancy map, not in the cells to avoid, not a blocked move, and for a diagonal neither
// side cell it brushes past blocked or avoided (no cutting an obstacle's corner). The cell the
// robot starts from is never checked: a robot the map puts inside an inflated obstacle may
// still drive out of it.
class MoveRules {
 public:
  MoveRules(const maps::GridSpec& grid, const maps::OccupancyMap* occupancy,
            const std::vector<Cell>& avoid);
  int rows() const { return rows_; }           // grid rows
  int cols() const { return cols_; }           // grid columns
  int cells() const { return rows_ * cols_; }  // number of cells
  double square() const { return square_; }    // cell edge, metres
  bool inside(Cell c) const {
    return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_;
  }
  int index(Cell c) const { return c.row * cols_ + c.col; }              // row-major index
  Cell cell(int index) const { return {index / cols_, index % cols_}; }  // inverse
  bool free(Cell c) const;  // on the grid and neither blocked nor avoided nor extra-blocked
  bool can_move(Cell from, int k) const;  // the one-cell move from `from` in direction k
  void block(Cell c);    // treat one more cell as blocked (e.g. a robot standing there)
  void unblock(Cell c);  // undo block() (the map and the avoided cells stay)
  // Why `target` cannot be entered: "blocked by 'box_a'", "blocked", "avoided (seen occupied)"
  // or "occupied by a robot"; "" if it is free.
  std::string target_problem(Cell target) const;

 private:
  int rows_, cols_;
  double square_;
  const maps::OccupancyMap* occupancy_;    // may be null
  std::vector<std::uint8_t> avoid_;  // rows*cols: 1 = in PlanRequest::avoid
  std::vector<std::uint8_t> extra_;  // rows*cols: 1 = block()ed
};

}  // namespace garcia::plan
