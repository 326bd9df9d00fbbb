// The map grid of an arena: rows x cols square cells, row growing South (down the map), col
// growing East, as in the thesis's host map (docs/protocol.md). Physics-free on purpose: agents,
// planners, episodes and the renderer use it without MuJoCo.
//
// Compass facings and their yaws: maps/compass.h.
// World frame: x East, y North, z up; yaw counter-clockwise from East (robot_hardware.h).
// origin_x/origin_y is the world position of the NORTH-WEST corner of cell (0, 0), so
//   centre of cell (r, c) = (origin_x + (c + 0.5) * square, origin_y - (r + 0.5) * square).
// North = row decreasing = yaw +pi/2. An arena declares its grid in MJCF as
//   <custom><numeric name="garcia_grid" data="rows cols square_m x0 y0 [z0]"/></custom>
// with z0 the height of the surface the cells lie on (default 0; a table top is higher).
#pragma once

#include <cmath>
#include <string>

#include "core/cell.h"
#include "maps/compass.h"

namespace garcia::maps {

inline constexpr int kMaxRowsCols = 100;  // largest map side the protocol allows (MAX_ROWS_COLS)

struct Point2 {
  double x = 0;  // metres, East
  double y = 0;  // metres, North
};

struct GridSpec {
  int rows = 10;           // number of rows (North-South extent = rows * square)
  int cols = 8;            // number of columns (East-West extent = cols * square)
  double square = 0.5;     // cell edge length, metres
  double origin_x = 0.0;   // world x of the north-west corner of cell (0, 0), metres
  double origin_y = 0.0;   // world y of the north-west corner of cell (0, 0), metres
  double surface_z = 0.0;  // world z of the surface the cells lie on, metres

  double width() const { return cols * square; }   // East-West size, metres
  double height() const { return rows * square; }  // North-South size, metres
  bool contains(int r, int c) const { return r >= 0 && r < rows && c >= 0 && c < cols; }  // in map
  bool contains(Cell cell) const { return contains(cell.row, cell.col); }      // same, for a Cell
  double cell_center_x(int c) const { return origin_x + (c + 0.5) * square; }  // world x of col c
  double cell_center_y(int r) const { return origin_y - (r + 0.5) * square; }  // world y of row r
  Point2 cell_center(int r, int c) const { return {cell_center_x(c), cell_center_y(r)}; }  // centre
  // Cell containing world point (x, y); may lie outside the map (check with contains()).
  Cell cell_of(double x, double y) const {
    return Cell{static_cast<int>(std::floor((origin_y - y) / square)),
                static_cast<int>(std::floor((x - origin_x) / square))};
  }
  // A description for messages, e.g. "10 x 8 grid of 0.5 m squares".
  std::string describe() const {
    return std::to_string(rows) + " x " + std::to_string(cols) + " grid of " +
           std::to_string(square).substr(0, 5) + " m squares";
  }
};

}  // namespace garcia::maps
