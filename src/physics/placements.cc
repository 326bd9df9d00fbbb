#include "physics/placements.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/generated_arena.h"

namespace garcia {

std::vector<RobotPlacement> spread_placements(const maps::GridSpec& grid, int n) {
  if (n < 0) throw std::invalid_argument("robot count must be >= 0");
  if (n > grid.rows * grid.cols) {
    throw std::invalid_argument("cannot place " + std::to_string(n) + " robots on a " +
                                grid.describe() + ": at most " +
                                std::to_string(grid.rows * grid.cols) +
                                " fit (one per cell); a larger arena is open-RxC (R, C up to " +
                                std::to_string(kMaxGeneratedSide) + ")");
  }
  std::vector<RobotPlacement> out;
  if (n == 0) return out;
  // A k_r x k_c lattice with the grid's aspect ratio and at least n points.
  const double aspect = static_cast<double>(grid.rows) / grid.cols;
  int kc = std::max(1, static_cast<int>(std::ceil(std::sqrt(n / aspect))));
  kc = std::min(kc, grid.cols);
  int kr = (n + kc - 1) / kc;
  while (kr > grid.rows) {
    ++kc;
    kr = (n + kc - 1) / kc;
  }
  const double sr = static_cast<double>(grid.rows) / kr, sc = static_cast<double>(grid.cols) / kc;
  for (int i = 0; i < n; ++i) {
    const int a = i / kc, b = i % kc;
    RobotPlacement p;
    // Bias toward the south-west of each block so the square (North, then East) has room.
    p.cell.row = std::clamp(static_cast<int>(std::floor((a + 1) * sr)) - 1, 0, grid.rows - 1);
    p.cell.col = std::clamp(static_cast<int>(std::floor(b * sc)), 0, grid.cols - 1);
    p.yaw = maps::kYawNorth;
    out.push_back(p);
  }
  return out;
}

}  // namespace garcia
