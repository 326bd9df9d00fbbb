// The one grid-cell type of the project: the wire protocol's cells, the arena's grid, the
// planners' and allocators' cells are all this. Row grows South (row 0 is the northmost), col
// grows East, both 0-based.
#pragma once

namespace garcia {

struct Cell {
  int row = 0;                                                 // 0 = northmost row
  int col = 0;                                                 // 0 = westmost column
  friend bool operator==(const Cell&, const Cell&) = default;  // same cell
};

inline constexpr int kUnsetCell = 9999;                        // the listings' "location unknown"
inline constexpr Cell kUnsetLocation{kUnsetCell, kUnsetCell};  // an unknown cell

}  // namespace garcia
